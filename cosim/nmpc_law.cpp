#include "cosim/nmpc_law.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "guidance/wind.h"

namespace standoff::cosim {

NmpcLaw::NmpcLaw(const AgentConfig& config)
    : controller_(config.nmpc),
      speed_margin_mps_(config.limits.vmax),
      phase_relief_(config.wind_phase_relief) {
  const int N = config.nmpc.horizon;
  plan_.resize(2, N);
  controller_.initialGuess(plan_);
  problem_.target_positions.resize(2, N + 1);
  const int partners = std::max(0, config.team_size - 1);
  problem_.partners.reserve(partners);
  spare_.reserve(partners);
  for (int j = 0; j < partners; ++j) {
    spare_.emplace_back();
    spare_.back().positions.resize(2, N + 1);
  }
}

void NmpcLaw::usePartners(int count) {
  // A default PartnerPrediction owns no heap memory, so emplacing one and popping a swapped-out
  // one only moves the pre-sized trajectories around.
  auto& used = problem_.partners;
  while (static_cast<int>(used.size()) > count) {
    spare_.emplace_back();
    std::swap(spare_.back(), used.back());
    used.pop_back();
  }
  while (static_cast<int>(used.size()) < count) {
    used.emplace_back();
    std::swap(used.back(), spare_.back());
    spare_.pop_back();
  }
}

LawOutput NmpcLaw::decide(const LawInput& in) {
  problem_.x0 = in.own;
  problem_.target_positions = in.target_positions;
  problem_.wind = in.wind.mean;
  problem_.gust = in.wind.gust;
  problem_.gust_decay = in.wind.gust_decay;
  // The phase weight gives way as the wind eats the airspeed margin (guidance/wind.h).
  problem_.phase_weight_scale =
      phase_relief_ ? guidance::phaseReliefScale(in.wind.mean.norm(), speed_margin_mps_) : 1.0;
  int count = 0;
  for (const AgentMessage* m : in.partners) count += m != nullptr;
  usePartners(count);
  // A partner taken as lost leaves the problem: no phase term, no collision term.
  int p = 0;
  for (int j = 0; j < static_cast<int>(in.partners.size()); ++j) {
    const AgentMessage* m = in.partners[j];
    if (!m) continue;
    guidance::PartnerPrediction& partner = problem_.partners[p++];
    // The partner meets its own gusts, which this aircraft does not know: the mean wind.
    controller_.predictPartner(m->state, m->plan, in.step - m->sent_step, partner.positions,
                               in.wind.mean);
    const std::optional<double> offset = in.view.desiredOffset(j);
    partner.keep_phase = offset.has_value();
    partner.desired_phase_offset = offset.value_or(0.0);
  }
  guidance::NmpcController::shiftWarmStart(plan_);
  const guidance::NmpcResult result = controller_.solve(problem_, plan_);
  LawOutput out;
  out.command = plan_.col(0);
  out.iterations = result.iterations;
  out.status = result.status;
  return out;
}

}  // namespace standoff::cosim
