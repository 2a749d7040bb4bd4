#pragma once
// Singer acceleration model (paper eqs 5-13, corrected in equations.md section 1).
//
// Per axis s = (p, p', a) with s' = A s + B w, A = [[0,1,0],[0,0,1],[0,0,-alpha]], B = e3 and
// E[w(t) w(tau)] = 2 alpha sigma_a^2 delta(t - tau), so the stationary Var(a) = sigma_a^2.
// The 6-state matrices are blockdiag(axis, axis) for the order (x, x', x'', y, y', y'').
#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::tracking {

using SingerAxisMatrix = Eigen::Matrix3d;

// Below this m = alpha * Ts the closed forms lose digits to cancellation (124 % error at
// m = 0.001 in double), so a cancellation-free power series in m is used instead. The series
// is exact in the limit alpha -> 0 and converges fast up to and beyond this switch point.
inline constexpr double kSingerSeriesThreshold = 0.5;

// Preconditions for all functions: Ts >= 0, alpha >= 0, sigma_a >= 0, all finite. Violations
// give a matrix full of NaN (so misuse is loud downstream rather than silently wrong).
SingerAxisMatrix singerAxisTransition(double Ts, double alpha);
SingerAxisMatrix singerAxisProcessNoise(double Ts, double alpha, double sigma_a);

// F = e^{A Ts} (eq 6) for the 6-state target.
TargetMatrix singerTransition(double Ts, double alpha);
// Q = int_0^Ts e^{At} B (2 alpha sigma_a^2) B^T e^{A^T t} dt for the 6-state target.
TargetMatrix singerProcessNoise(double Ts, double alpha, double sigma_a);

}  // namespace standoff::tracking
