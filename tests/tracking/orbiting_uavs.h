#pragma once
// The test geometry of the tracking tests: two UAVs orbiting the target at the standoff distance
// (500 m) and the orbit rate (0.08 rad/s), 90 degrees apart (the paper's goal), so that their
// range directions are orthogonal.
#include <cmath>

#include <Eigen/Core>

namespace standoff::tracking::test {

struct UavPair {
  Eigen::Vector2d first, second;
};

// Their positions at step k (period Ts), the first at bearing theta0 from the target at k = 0.
inline UavPair orbitingUavs(const Eigen::Vector2d& target, double theta0, double Ts, int k) {
  const double theta = theta0 + 0.08 * Ts * k;
  return {target + 500.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta)),
          target + 500.0 * Eigen::Vector2d(-std::sin(theta), std::cos(theta))};
}

}  // namespace standoff::tracking::test
