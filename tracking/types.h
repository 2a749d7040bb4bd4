#pragma once
// Shared value types of the tracking module: the Singer target state and a radar measurement.
#include <Eigen/Core>

namespace standoff::tracking {

// Target state, two independent Singer axes: (x, xdot, xddot, y, ydot, yddot), SI units.
using TargetVector = Eigen::Matrix<double, 6, 1>;
using TargetMatrix = Eigen::Matrix<double, 6, 6>;

// One MTIR return relative to the observing UAV. The azimuth is atan2(dy, dx) of the target
// seen from the UAV: measured from the x axis, counter-clockwise, in (-pi, pi].
struct Measurement {
  double range_m = 0.0;
  double azimuth_rad = 0.0;
};

// A track as exchanged between UAVs: estimate and its covariance.
struct Track {
  TargetVector x = TargetVector::Zero();
  TargetMatrix P = TargetMatrix::Identity();
};

// Index of the position components inside TargetVector.
inline constexpr int kPosX = 0;
inline constexpr int kPosY = 3;

inline Eigen::Vector2d positionOf(const TargetVector& x) { return {x(kPosX), x(kPosY)}; }
inline Eigen::Vector2d velocityOf(const TargetVector& x) { return {x(kPosX + 1), x(kPosY + 1)}; }

}  // namespace standoff::tracking
