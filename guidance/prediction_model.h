#pragma once
// The discrete prediction model used INSIDE the NMPC (eq. 4), and the propagation of a partner's
// predicted positions from its last message (state + previous plan shifted per eq. 58).
#include <cmath>

#include <Eigen/Core>

#include "guidance/nmpc_options.h"
#include "guidance/uav_model.h"

namespace standoff::guidance {

using ControlSequence = Eigen::Matrix<double, 2, Eigen::Dynamic>;   // column k = u_k, k < N
using PositionSequence = Eigen::Matrix<double, 2, Eigen::Dynamic>;  // column k = p_k, k <= N

// x_{k+1} = f_d(x_k, u_k). Kinematics are Euler in both modes; the lag states are
// v' = a_v v + (1 - a_v) u_v with a_v = 1 - Ts/tau_v (Euler, eq. 4) or e^{-Ts/tau_v} (exact),
// so that one code path serves both and the Jacobians stay simple. A constant wind (the
// aircraft's estimate) drifts the positions by Ts w per step: v is the airspeed and psi the
// heading, and a constant drift leaves every Jacobian as it is.
struct PredictionModel {
  double ts = 0.5;
  double a_v = -0.5;                               // lag retention per step for the speed
  double a_w = -0.5;                               // lag retention per step for the turn rate
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();  // m/s, held over the horizon

  static PredictionModel fromOptions(const NmpcOptions& options);

  UavState step(const UavState& x, const Control& u) const {
    UavState next;
    next(kX) = x(kX) + ts * (x(kV) * std::cos(x(kPsi)) + wind.x());
    next(kY) = x(kY) + ts * (x(kV) * std::sin(x(kPsi)) + wind.y());
    next(kPsi) = x(kPsi) + ts * x(kOmega);
    next(kV) = a_v * x(kV) + (1.0 - a_v) * u(0);
    next(kOmega) = a_w * x(kOmega) + (1.0 - a_w) * u(1);
    return next;
  }
};

// Positions k = 0..horizon of a UAV starting at x0 and flying `controls`; when the sequence is
// shorter than the horizon its last control is held (the shift of eq. 58 does the same). `out`
// is resized to 2 x (horizon + 1); it does not allocate when already that size.
void predictPositions(const UavState& x0, const ControlSequence& controls, int horizon,
                      const PredictionModel& model, PositionSequence& out);

// Positions k = 0..horizon from now of a partner that sent `state` and `plan` (its controls, u0
// first) age_steps ago (a negative age counts as 0). The plan was computed one step before it
// was sent, so it is shifted by one (eq. 58); the partner is rolled forward past the age, the
// plan's last control held; a partner without a plan flies `no_plan`. With age 0 this is
// predictPositions over the shifted plan. `out` is resized to 2 x (horizon + 1); it does not
// allocate when already that size.
void predictPartnerPositions(const UavState& state, const ControlSequence& plan, int age_steps,
                             int horizon, const PredictionModel& model, const Control& no_plan,
                             PositionSequence& out);

// The warm start of eq. 58: {u1, ..., u_{N-1}, u_{N-1}}. In place, no allocation.
void shiftControls(ControlSequence& controls);

// The first guess of eq. 57: u = (vd, vd / rd) at every step (eq. 57 prints vd/r, read as vd/rd).
void nominalControls(const NmpcOptions& options, ControlSequence& out);

}  // namespace standoff::guidance
