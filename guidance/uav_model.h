#pragma once
// The fixed-wing UAV model of the paper (eq. 1): unicycle kinematics with first-order lags on
// speed and turn rate, and the aircraft's actuator limits (eqs. 2-3).
#include <cmath>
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

// The air velocity: the airspeed v along the heading psi (what the aircraft flies through the
// air mass; eq. 1's kinematics in still air).
inline Eigen::Vector2d airVelocity(const UavState& x) {
  return x(kV) * Eigen::Vector2d(std::cos(x(kPsi)), std::sin(x(kPsi)));
}
// The wind triangle: the velocity over the ground is the air velocity plus the wind.
inline Eigen::Vector2d groundVelocity(const UavState& x, const Eigen::Vector2d& wind) {
  return airVelocity(x) + wind;
}

// Continuous-time right-hand side of eq. 1, in a wind: psi is the heading and v the airspeed, so
// the wind only adds to the position's rate (u_v commands airspeed).
UavState uavDerivative(const UavState& x, const Control& u, const UavDynamics& dynamics,
                       const Eigen::Vector2d& wind = Eigen::Vector2d::Zero());

// The truth that flies in the co-simulation: classical RK4 over dt split into `substeps`, with
// the command and the wind held constant (zero-order hold). The caller applies
// AircraftLimits::applied first.
UavState integrateTruth(const UavState& x, const Control& u_applied, double dt, int substeps,
                        const UavDynamics& dynamics,
                        const Eigen::Vector2d& wind = Eigen::Vector2d::Zero());

}  // namespace standoff::guidance
