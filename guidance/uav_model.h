#pragma once
// The fixed-wing UAV model of the paper (eq. 1): unicycle kinematics with first-order lags on
// speed and turn rate, and the aircraft's actuator limits (eqs. 2-3).
#include <string>

#include <Eigen/Core>

namespace standoff::guidance {

using UavState = Eigen::Matrix<double, 5, 1>;  // x [m], y [m], psi [rad], v [m/s], omega [rad/s]
using Control = Eigen::Vector2d;               // u_v [m/s], u_omega [rad/s]

enum StateIndex : int { kX = 0, kY = 1, kPsi = 2, kV = 3, kOmega = 4 };

struct AircraftLimits {
  double v0 = 40.0;    // nominal airspeed [m/s]; the speed command stays in v0 +- vmax
  double vmax = 10.0;  // largest |u_v - v0| [m/s]
  double wmax = 0.2;   // largest |u_omega| [rad/s]
  bool hard = true;    // true: the aircraft cannot fly commands beyond the limits (it saturates)

  Control lower() const { return Control(v0 - vmax, -wmax); }
  Control upper() const { return Control(v0 + vmax, wmax); }
  // Clamps into the box, whatever `hard` says.
  Control saturate(const Control& u) const;
  // What the aircraft flies: the saturated command when the limits are hard, else the command.
  Control applied(const Control& u) const { return hard ? saturate(u) : u; }
  // True when u lies inside the box (with a small slack for rounding).
  bool within(const Control& u, double slack = 1e-9) const;
  // Empty when valid, else "field: reason".
  std::string validate() const;
};

struct UavDynamics {
  double tau_v = 1.0 / 3.0;  // speed response time constant [s] (Table 1)
  double tau_w = 1.0 / 3.0;  // turn-rate response time constant [s] (Table 1)
  std::string validate() const;
};

// Continuous-time right-hand side of eq. 1.
UavState uavDerivative(const UavState& x, const Control& u, const UavDynamics& dynamics);

// The truth that flies in the co-simulation: classical RK4 over dt split into `substeps`, with
// the command held constant (zero-order hold). The caller applies AircraftLimits::applied first.
UavState integrateTruth(const UavState& x, const Control& u_applied, double dt, int substeps,
                        const UavDynamics& dynamics);

}  // namespace standoff::guidance
