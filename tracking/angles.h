#pragma once
// Angle helpers. Every angle difference in the module goes through wrapAngle so that an
// azimuth jumping from +pi to -pi is a small innovation, not a 2*pi one.
#include <cmath>

namespace standoff::tracking {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

inline constexpr double degToRad(double deg) { return deg * (kPi / 180.0); }
inline constexpr double radToDeg(double rad) { return rad * (180.0 / kPi); }

// Wraps to (-pi, pi] in constant time (no loop, so a huge or corrupt angle costs the same as a
// small one). std::remainder gives [-pi, pi]; only the -pi end needs moving.
inline double wrapAngle(double a) {
  double r = std::remainder(a, kTwoPi);
  if (r <= -kPi) r += kTwoPi;
  return r;
}

}  // namespace standoff::tracking
