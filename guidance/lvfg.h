#pragma once
// Lyapunov vector field guidance, the paper's baseline (eqs. 59-66, corrected in
// equations.md section 5): a counter-clockwise field converging to the standoff circle, shifted by
// the target velocity, tracked by a heading-rate law; phase kept by the speed command.
#include <string>

#include <Eigen/Core>

#include "guidance/uav_model.h"

namespace standoff::guidance {

struct LvfgOptions {
  double vd = 40.0;   // desired UAV speed [m/s] (Table 1)
  double rd = 500.0;  // standoff distance [m]
  double kv = 0.12;   // phase-keeping speed gain [1/s] (Table 1)
  double kw = 2.0;    // heading gain [1/s] (Table 1)
  // false: eq. 62 as printed, 4 vd rd r^2 / (r^2 + rd^2)^2 (paper fidelity);
  // true: the exact rate of the desired heading along the relative motion (equations.md).
  bool exact_heading_rate = false;
  bool compensate_target_velocity = true;  // eqs. 63-64
  // true: eq. 64 is solved for the airspeed the phase loop commands (eq. 65; saturated when the
  // limits are hard) instead of vd, so that the heading holds the field at the speed actually
  // flown. Solved for vd, a UAV speeding up or slowing down to keep the phase flies off the
  // field: measured, LVFG's mean standoff error 9.26 -> 6.33 m (bundled network, still air) and
  // 14.93 -> 7.77 m in 8 m/s of wind (docs/contract.md).
  bool heading_for_speed = false;
  std::string validate() const;
};

struct LvfgCommand {
  Control u = Control::Zero();          // what to fly: the law's command, saturated when hard
  Control commanded = Control::Zero();  // the law's own command before saturation
  double desired_heading = 0.0;         // psi_d [rad]
  // |v_target| >= vd: eq. 64 has no positive root; the UAV flies the field direction at its
  // largest speed (v0 + vmax) and phase keeping is suspended.
  bool target_faster_than_uav = false;
};

// The field of eq. 59 at delta = p - p_target (|field| = vd, CCW circulation).
Eigen::Vector2d lvfgField(const Eigen::Vector2d& delta, double vd, double rd);

// The positive root of eq. 64, or a negative value when the target is at least as fast as vd.
double lvfgSpeedScale(const Eigen::Vector2d& field, const Eigen::Vector2d& target_velocity,
                      double vd);

// Signed counter-clockwise phase gap (theta_neighbour - theta_own) mod 2 pi in [0, 2 pi), with
// theta = atan2 of each UAV's position relative to the target.
double ccwPhaseGap(const Eigen::Vector2d& own_position, const Eigen::Vector2d& neighbour_position,
                   const Eigen::Vector2d& target_position);

// One LVFG step. ccw_gap_rad is the gap to the counter-clockwise neighbour (ccwPhaseGap) and
// desired_gap_rad its desired value (pi for two UAVs, 2 pi / n for n): eq. 65 from this UAV's own
// point of view, u_v = vd + kv (gap - desired) rd; for two UAVs this reproduces eq. 66 for the
// partner. With n > 2 a UAV may instead pass the mean of (ccw gap - desired) and
// (desired - cw gap) as ccw_gap_rad - desired_gap_rad, i.e. ccw_gap_rad = desired +
// 0.5 (ccw - cw); both keep equal spacing.
LvfgCommand lvfgCommand(const UavState& uav, const Eigen::Vector2d& target_position,
                        const Eigen::Vector2d& target_velocity, double ccw_gap_rad,
                        double desired_gap_rad, const LvfgOptions& options,
                        const AircraftLimits& limits);

}  // namespace standoff::guidance
