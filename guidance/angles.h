#pragma once
// Angle helpers shared by the guidance laws. Differences of angles are always wrapped, because
// the laws compare headings and phases that live on a circle.
#include <cmath>

namespace standoff::guidance {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// Wraps to (-pi, pi].
inline double wrapToPi(double angle) {
  double wrapped = std::fmod(angle + kPi, kTwoPi);
  if (wrapped <= 0.0) wrapped += kTwoPi;
  return wrapped - kPi;
}

// Wraps to [0, 2 pi): used for signed counter-clockwise phase gaps.
inline double wrapToTwoPi(double angle) {
  double wrapped = std::fmod(angle, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

}  // namespace standoff::guidance
