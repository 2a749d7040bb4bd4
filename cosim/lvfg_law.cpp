#include "cosim/lvfg_law.h"

#include <cmath>

namespace standoff::cosim {

LvfgLaw::LvfgLaw(const AgentConfig& config)
    : options_(config.lvfg),
      limits_(config.limits),
      horizon_(config.nmpc.horizon),
      nominal_speed_(config.limits.v0),
      model_(guidance::PredictionModel::fromOptions(config.nmpc)),
      plan_(guidance::ControlSequence::Zero(2, config.nmpc.horizon)),
      neighbour_(2, config.nmpc.horizon + 1) {
  plan_.row(0).setConstant(config.limits.v0);
}

LawOutput LvfgLaw::decide(const LawInput& in) {
  const Eigen::Vector2d target = tracking::positionOf(in.fused.x);
  // In the air mass's frame the target moves at v_t - w, and the field is flown through the air
  // (Summers, Akella and Mears' standoff guidance in wind): the law sees the target's velocity
  // relative to the air, and the neighbour drifts with the same wind.
  const Eigen::Vector2d target_vel = tracking::velocityOf(in.fused.x) - in.wind.now();
  model_.wind = in.wind.mean;
  const int ccw = in.view.ccwNeighbour();
  const double desired = in.view.desiredGap();
  double gap = desired;  // alone, or no news of the neighbour: no speed correction
  if (ccw >= 0 && in.partners[ccw]) {
    const AgentMessage& m = *in.partners[ccw];
    guidance::predictPartnerPositions(m.state, m.plan, in.step - m.sent_step, horizon_, model_,
                                      guidance::Control(nominal_speed_, 0.0), neighbour_);
    const Eigen::Vector2d a = in.own.head<2>() - target;
    const Eigen::Vector2d b = neighbour_.col(0) - target;
    gap = std::fmod(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * M_PI);
    if (gap < 0) gap += 2 * M_PI;
  }
  const guidance::LvfgCommand cmd =
      guidance::lvfgCommand(in.own, target, target_vel, gap, desired, options_, limits_);
  LawOutput out;
  // Before saturation: limit_violation_frac reports how often LVFG asks for more.
  out.command = cmd.commanded;
  plan_.colwise() = out.command;
  return out;
}

}  // namespace standoff::cosim
