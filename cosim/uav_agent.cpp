#include "cosim/uav_agent.h"

#include <chrono>
#include <cmath>

#include "tracking/target_prediction.h"
#include "tracking/track_fusion.h"

namespace standoff::cosim {
namespace {

using guidance::Control;
using guidance::ControlSequence;
using guidance::PositionSequence;

double microsecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

const char* lawName(Law law) { return law == Law::Nmpc ? "nmpc" : "lvfg"; }

UavAgent::UavAgent(const AgentConfig& config, const guidance::UavState& initial,
                   uint64_t radar_seed)
    : config_(config),
      state_(initial),
      radar_(config.radar, radar_seed),
      ekf_(config.ekf),
      latest_(config.team_size),
      view_(config.id, config.team_size, config.timeout_steps) {
  if (config_.law == Law::Nmpc) {
    nmpc_ = std::make_unique<guidance::NmpcController>(config_.nmpc);
    plan_.resize(2, config_.nmpc.horizon);
    nmpc_->initialGuess(plan_);
  } else {
    plan_ = ControlSequence::Zero(2, config_.nmpc.horizon);
    plan_.row(0).setConstant(config_.limits.v0);
  }
}

void UavAgent::sense(const Eigen::Vector2d& target_true) {
  const Eigen::Vector2d own(state_(guidance::kX), state_(guidance::kY));
  ekf_.predict();
  const std::optional<tracking::Measurement> z = radar_.sample(target_true, own);
  measured_ = false;
  last_range_.reset();
  if (z) {
    const tracking::UpdateStatus status = ekf_.update(*z, own, radar_.noiseCovariance());
    measured_ =
        status == tracking::UpdateStatus::Accepted || status == tracking::UpdateStatus::Initialised;
    last_range_ = z->range_m;
  }
}

AgentMessage UavAgent::message(int step) const {
  AgentMessage m;
  m.sender = config_.id;
  m.sent_step = step;
  m.state = state_;
  m.plan.reserve(plan_.cols());
  for (int k = 0; k < plan_.cols(); ++k) m.plan.emplace_back(plan_.col(k));
  m.has_track = ekf_.initialised();
  if (m.has_track) m.track = ekf_.track();
  return m;
}

void UavAgent::receive(const std::vector<AgentMessage>& messages) {
  for (const AgentMessage& m : messages) {
    auto& slot = latest_[m.sender];
    if (!slot || slot->sent_step < m.sent_step) slot = m;
    view_.heard(m.sender, m.sent_step);
  }
}

tracking::Track UavAgent::partnerTrackNow(const AgentMessage& m, int step) const {
  // A delayed track is brought to the present with the target model before it is fused.
  tracking::Track t = m.track;
  const auto& F = ekf_.transition();
  const auto& Q = ekf_.processNoise();
  for (int age = step - m.sent_step; age > 0; --age) {
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + Q;
  }
  return t;
}

void UavAgent::predictPartnerPositions(const AgentMessage& m, int step,
                                       PositionSequence& out) const {
  // The plan in a message was computed one step before it was sent, and the message may be old:
  // shift it by one (eq. 58) and roll the partner forward past its age, then keep k = 0..N.
  const int N = config_.nmpc.horizon;
  const int age = std::max(0, step - m.sent_step);
  const int steps = age + N;
  ControlSequence controls(2, steps);
  const int plan_len = static_cast<int>(m.plan.size());
  for (int k = 0; k < steps; ++k) {
    const int src = plan_len == 0 ? -1 : std::min(k + 1, plan_len - 1);
    controls.col(k) = src < 0 ? Control(config_.limits.v0, 0.0) : m.plan[src];
  }
  PositionSequence all(2, steps + 1);
  const auto model = guidance::PredictionModel::fromOptions(config_.nmpc);
  guidance::predictPositions(m.state, controls, steps, model, all);
  out = all.rightCols(N + 1);
}

bool UavAgent::heard(int slot) const {
  return slot != config_.id && latest_[slot] && view_.alive(slot);
}

AgentDecision UavAgent::decide(int step) {
  step_ = step;
  view_.update(step);
  // Fusion: own track with what the partners still heard last said about theirs.
  std::vector<tracking::Track> partner_tracks;
  if (config_.fusion)
    for (int j = 0; j < config_.team_size; ++j)
      if (heard(j) && latest_[j]->has_track)
        partner_tracks.push_back(partnerTrackNow(*latest_[j], step));

  AgentDecision d;
  if (ekf_.initialised()) {
    d.has_estimate = true;
    const tracking::Track own = ekf_.track();
    if (partner_tracks.empty())
      d.fused = own;
    else if (partner_tracks.size() == 1)
      d.fused = tracking::fuseTwoTracks(own, partner_tracks.front());
    else
      d.fused = tracking::fuseTracks(own, partner_tracks);
  } else if (!partner_tracks.empty()) {
    d.has_estimate = true;
    d.fused = partner_tracks.front();
  }

  if (!d.has_estimate) {
    // Nothing known of the target yet: hold a nominal orbit until a detection arrives.
    d.command = Control(config_.limits.v0, config_.limits.v0 / config_.nmpc.rd);
  } else {
    const AgentDecision law =
        config_.law == Law::Nmpc ? decideNmpc(d.fused) : decideLvfg(d.fused, step);
    d.command = law.command;
    d.solve_us = law.solve_us;
    d.iterations = law.iterations;
  }
  d.flown = config_.limits.applied(d.command);
  return d;
}

AgentDecision UavAgent::decideNmpc(const tracking::Track& fused) {
  const auto start = std::chrono::steady_clock::now();
  const int N = config_.nmpc.horizon;
  guidance::NmpcProblem problem;
  problem.x0 = state_;
  problem.target_positions.resize(2, N + 1);
  tracking::predictTargetPositions(fused.x, ekf_.transition(), problem.target_positions);
  // A partner taken as lost leaves the problem: no phase term, no collision term.
  for (int j = 0; j < config_.team_size; ++j) {
    if (!heard(j)) continue;
    guidance::PartnerPrediction p;
    predictPartnerPositions(*latest_[j], step_, p.positions);
    const std::optional<double> offset = view_.desiredOffset(j);
    p.keep_phase = offset.has_value();
    p.desired_phase_offset = offset.value_or(0.0);
    problem.partners.push_back(std::move(p));
  }
  guidance::NmpcController::shiftWarmStart(plan_);
  const guidance::NmpcResult result = nmpc_->solve(problem, plan_);
  AgentDecision d;
  d.command = plan_.col(0);
  d.iterations = result.iterations;
  d.solve_us = microsecondsSince(start);
  return d;
}

AgentDecision UavAgent::decideLvfg(const tracking::Track& fused, int step) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Vector2d target = tracking::positionOf(fused.x);
  const Eigen::Vector2d target_vel = tracking::velocityOf(fused.x);
  const int ccw = view_.ccwNeighbour();
  const double desired = view_.desiredGap();
  double gap = desired;  // alone, or no news of the neighbour: no speed correction
  if (ccw >= 0 && latest_[ccw]) {
    PositionSequence predicted;
    predictPartnerPositions(*latest_[ccw], step, predicted);
    const Eigen::Vector2d a = state_.head<2>() - target;
    const Eigen::Vector2d b = predicted.col(0) - target;
    gap = std::fmod(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * M_PI);
    if (gap < 0) gap += 2 * M_PI;
  }
  const guidance::LvfgCommand cmd =
      guidance::lvfgCommand(state_, target, target_vel, gap, desired, config_.lvfg, config_.limits);
  AgentDecision d;
  d.command = cmd.commanded;  // before saturation: limit_violation_frac reports how often LVFG asks
                              // for more
  // The LVFG "plan" sent to partners is its current command held over the horizon.
  plan_.colwise() = d.command;
  d.solve_us = microsecondsSince(start);
  return d;
}

void UavAgent::fly(const Control& flown) {
  state_ =
      guidance::integrateTruth(state_, flown, config_.Ts, config_.truth_substeps, config_.dynamics);
}

}  // namespace standoff::cosim
