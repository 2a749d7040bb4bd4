#include "guidance/uav_model.h"

#include <algorithm>
#include <cmath>

namespace standoff::guidance {

Control AircraftLimits::saturate(const Control& u) const {
  return Control(std::clamp(u(0), v0 - vmax, v0 + vmax), std::clamp(u(1), -wmax, wmax));
}

bool AircraftLimits::within(const Control& u, double slack) const {
  return std::abs(u(0) - v0) <= vmax + slack && std::abs(u(1)) <= wmax + slack;
}

std::string AircraftLimits::validate() const {
  if (!(v0 > 0.0)) return "v0: must be > 0";
  if (!(vmax > 0.0)) return "vmax: must be > 0";
  if (!(vmax < v0)) return "vmax: must be < v0 (the aircraft cannot stop)";
  if (!(wmax > 0.0)) return "wmax: must be > 0";
  return {};
}

std::string UavDynamics::validate() const {
  if (!(tau_v > 0.0)) return "tau_v: must be > 0";
  if (!(tau_w > 0.0)) return "tau_w: must be > 0";
  return {};
}

UavState uavDerivative(const UavState& x, const Control& u, const UavDynamics& dynamics,
                       const Eigen::Vector2d& wind) {
  UavState dx;
  dx(kX) = x(kV) * std::cos(x(kPsi)) + wind.x();
  dx(kY) = x(kV) * std::sin(x(kPsi)) + wind.y();
  dx(kPsi) = x(kOmega);
  dx(kV) = (u(0) - x(kV)) / dynamics.tau_v;
  dx(kOmega) = (u(1) - x(kOmega)) / dynamics.tau_w;
  return dx;
}

UavState integrateTruth(const UavState& x, const Control& u_applied, double dt, int substeps,
                        const UavDynamics& dynamics, const Eigen::Vector2d& wind) {
  const int n = std::max(substeps, 1);
  const double h = dt / n;
  UavState s = x;
  for (int i = 0; i < n; ++i) {
    const UavState k1 = uavDerivative(s, u_applied, dynamics, wind);
    const UavState k2 = uavDerivative(s + 0.5 * h * k1, u_applied, dynamics, wind);
    const UavState k3 = uavDerivative(s + 0.5 * h * k2, u_applied, dynamics, wind);
    const UavState k4 = uavDerivative(s + h * k3, u_applied, dynamics, wind);
    s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

}  // namespace standoff::guidance
