#pragma once
// The air the aircraft fly in: a steady wind given as meteorologists give it (the speed and the
// direction it blows FROM, clockwise from north), and the turbulence level whose gusts are added
// to it (guidance/dryden.h). Positions are x east, y north (SUMO's network frame).
#include <cmath>

#include <Eigen/Core>

#include "options/enum_names.h"

namespace standoff::guidance {

// The severity levels of MIL-F-8785C / MIL-HDBK-1797's low-altitude model: the wind speed at
// 20 ft that sets the gusts' intensity is 15, 30 and 45 knots.
enum class Turbulence { None, Light, Moderate, Severe };

inline constexpr options::EnumName<Turbulence> kTurbulenceNames[] = {
    {Turbulence::None, "none"},
    {Turbulence::Light, "light"},
    {Turbulence::Moderate, "moderate"},
    {Turbulence::Severe, "severe"},
};
constexpr const auto& enumNames(Turbulence) { return kTurbulenceNames; }

// The wind vector (where the air goes, m/s) of a wind of `speed_mps` blowing from `from_deg`:
// from 0 (north) it blows towards -y, from 90 (east) towards -x.
inline Eigen::Vector2d steadyWind(double speed_mps, double from_deg) {
  const double from = from_deg * M_PI / 180.0;
  return -speed_mps * Eigen::Vector2d(std::sin(from), std::cos(from));
}

// How much of the NMPC's phase weight stays in a wind of `wind_mps` (wind.phase_relief). Holding
// the circle takes airspeeds up to |w| away from v0 on top of what the car's motion takes; once
// the wind uses more than half of the margin `speed_margin_mps` (the aircraft's vmax), the
// antipodal spacing can no longer be flown without leaving the circle, and the phase weight
// gives way linearly, down to a fifth when the wind takes the whole margin. 1 in still air.
inline double phaseReliefScale(double wind_mps, double speed_margin_mps) {
  if (!(wind_mps > 0) || !(speed_margin_mps > 0)) return 1.0;
  const double scale = 2.0 * (speed_margin_mps - wind_mps) / speed_margin_mps;
  return scale > 1.0 ? 1.0 : scale < 0.2 ? 0.2 : scale;
}

}  // namespace standoff::guidance
