#pragma once
// Chi-square intervals and NEES for the Monte Carlo consistency tests of the filters.
#include <cmath>

#include <Eigen/Cholesky>

#include "tracking/types.h"

namespace standoff::tracking::test {

// Wilson-Hilferty approximation of the chi-square quantile with dof degrees of freedom.
inline double chiSquareQuantile(double dof, double standard_normal_quantile) {
  const double c = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - c + standard_normal_quantile * std::sqrt(c), 3);
}

struct Interval {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }
};

// 95 % interval of the average of `runs` independent chi-square(dim) variables.
inline Interval averageChiSquareInterval(int dim, int runs) {
  const double dof = double(dim) * runs;
  return {chiSquareQuantile(dof, -1.959963984540054) / runs,
          chiSquareQuantile(dof, 1.959963984540054) / runs};
}

inline double nees(const Track& track, const TargetVector& truth) {
  const TargetVector e = track.x - truth;
  return e.dot(Eigen::LLT<TargetMatrix>(track.P).solve(e));
}

// The NEES of the track's position alone (dimension 2): its 2x2 position block against truth.
inline double positionNees(const Track& track, const Eigen::Vector2d& truth) {
  Eigen::Matrix2d P;
  P << track.P(kPosX, kPosX), track.P(kPosX, kPosY), track.P(kPosY, kPosX), track.P(kPosY, kPosY);
  const Eigen::Vector2d e = positionOf(track.x) - truth;
  return e.dot(Eigen::LLT<Eigen::Matrix2d>(P).solve(e));
}

}  // namespace standoff::tracking::test
