#include "guidance/lvfg.h"

#include <algorithm>
#include <cmath>

#include "guidance/angles.h"

namespace standoff::guidance {

std::string LvfgOptions::validate() const {
  if (!(vd > 0.0) || !std::isfinite(vd)) return "vd: must be > 0";
  if (!(rd > 0.0) || !std::isfinite(rd)) return "rd: must be > 0";
  if (!(kv >= 0.0) || !std::isfinite(kv)) return "kv: must be >= 0";
  if (!(kw >= 0.0) || !std::isfinite(kw)) return "kw: must be >= 0";
  return {};
}

Eigen::Vector2d lvfgField(const Eigen::Vector2d& delta, double vd, double rd) {
  const double r = std::max(delta.norm(), 1e-9);
  const double r2 = r * r, rd2 = rd * rd;
  const double scale = -vd / (r * (r2 + rd2));
  return scale * Eigen::Vector2d(delta.x() * (r2 - rd2) + delta.y() * (2.0 * r * rd),
                                 delta.y() * (r2 - rd2) - delta.x() * (2.0 * r * rd));
}

double lvfgSpeedScale(const Eigen::Vector2d& field, const Eigen::Vector2d& target_velocity,
                      double vd) {
  // (|f|^2) a^2 + 2 (f.vt) a + (|vt|^2 - vd^2) = 0; product of roots < 0 iff |vt| < vd.
  const double a = field.squaredNorm();
  const double b = field.dot(target_velocity);
  const double c = target_velocity.squaredNorm() - vd * vd;
  if (!(c < 0.0) || a <= 0.0) return -1.0;
  return (-b + std::sqrt(b * b - a * c)) / a;
}

double ccwPhaseGap(const Eigen::Vector2d& own_position, const Eigen::Vector2d& neighbour_position,
                   const Eigen::Vector2d& target_position) {
  const Eigen::Vector2d a = own_position - target_position;
  const Eigen::Vector2d b = neighbour_position - target_position;
  return wrapToTwoPi(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
}

LvfgCommand lvfgCommand(const UavState& uav, const Eigen::Vector2d& target_position,
                        const Eigen::Vector2d& target_velocity, double ccw_gap_rad,
                        double desired_gap_rad, const LvfgOptions& options,
                        const AircraftLimits& limits) {
  LvfgCommand command;
  const Eigen::Vector2d delta = uav.head<2>() - target_position;
  const double r = std::max(delta.norm(), 1e-9);
  const double rd = options.rd;
  const Eigen::Vector2d field = lvfgField(delta, options.vd, rd);

  // Eq. 65: the phase loop's airspeed.
  const double phase_speed = options.vd + options.kv * (ccw_gap_rad - desired_gap_rad) * rd;
  const double flown_speed =
      options.heading_for_speed ? limits.applied(Control(phase_speed, 0.0))(0) : options.vd;
  Eigen::Vector2d desired_velocity = field;
  if (options.compensate_target_velocity) {
    const double alpha = lvfgSpeedScale(field, target_velocity, flown_speed);
    if (alpha > 0.0) {
      desired_velocity = target_velocity + alpha * field;
    } else {
      command.target_faster_than_uav = true;
    }
  }
  command.desired_heading = std::atan2(desired_velocity.y(), desired_velocity.x());

  double heading_rate;
  if (options.exact_heading_rate) {
    // d/dt of atan2(delta) + 2 atan(r/rd) along the relative motion.
    const Eigen::Vector2d relative_velocity =
        uav(kV) * Eigen::Vector2d(std::cos(uav(kPsi)), std::sin(uav(kPsi))) - target_velocity;
    heading_rate =
        (delta.x() * relative_velocity.y() - delta.y() * relative_velocity.x()) / (r * r) +
        2.0 * rd * delta.dot(relative_velocity) / (r * (r * r + rd * rd));
  } else {
    const double s = r * r + rd * rd;
    heading_rate = 4.0 * options.vd * rd * r * r / (s * s);  // eq. 62 as printed
  }
  // Eq. 61 with the heading error wrapped (the paper omits the wrap).
  command.commanded(1) = -options.kw * wrapToPi(uav(kPsi) - command.desired_heading) + heading_rate;

  if (command.target_faster_than_uav) {
    command.commanded(0) = limits.v0 + limits.vmax;
  } else {
    command.commanded(0) = phase_speed;
  }
  command.u = limits.applied(command.commanded);
  return command;
}

}  // namespace standoff::guidance
