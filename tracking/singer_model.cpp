#include "tracking/singer_model.h"

#include <array>
#include <cmath>
#include <limits>

namespace standoff::tracking {
namespace {

// Number of series terms. The terms of every series below are bounded by (2m)^s / s!, so at
// the switch point m = 0.5 term 30 is ~1e-32 of the leading one: far below double precision.
constexpr int kSeriesTerms = 30;
constexpr int kFactorialTableSize = kSeriesTerms + 3;

constexpr std::array<double, kFactorialTableSize> makeInverseFactorials() {
  std::array<double, kFactorialTableSize> table{};
  double factorial = 1.0;
  for (int n = 0; n < kFactorialTableSize; ++n) {
    if (n > 0) factorial *= n;
    table[n] = 1.0 / factorial;
  }
  return table;
}
constexpr std::array<double, kFactorialTableSize> kInverseFactorial = makeInverseFactorials();

bool validInputs(double Ts, double alpha, double sigma_a) {
  return std::isfinite(Ts) && std::isfinite(alpha) && std::isfinite(sigma_a) && Ts >= 0.0 &&
         alpha >= 0.0 && sigma_a >= 0.0;
}

SingerAxisMatrix nanAxisMatrix() {
  return SingerAxisMatrix::Constant(std::numeric_limits<double>::quiet_NaN());
}

// Column e^{At} e3 has entries f_i(t) = sum_n (-alpha)^n t^(n+k_i) / (n+k_i)! with k = (2, 1, 0)
// for (position, velocity, acceleration). Integrating f_i f_j over [0, Ts] and grouping the
// double sum by s = n + n' gives
//   int f_i f_j = Ts^(k_i+k_j+1) sum_s (-m)^s C_s / (s + k_i + k_j + 1),
//   C_s = sum_{n=0..s} 1 / ((n+k_i)! (s-n+k_j)!),
// which has no cancellation for small m.
double seriesIntegralOfProduct(double Ts, double m, int ki, int kj) {
  double sum = 0.0;
  double minus_m_power = 1.0;
  for (int s = 0; s < kSeriesTerms; ++s) {
    double c = 0.0;
    for (int n = 0; n <= s; ++n) c += kInverseFactorial[n + ki] * kInverseFactorial[s - n + kj];
    sum += minus_m_power * c / (s + ki + kj + 1);
    minus_m_power *= -m;
  }
  return std::pow(Ts, ki + kj + 1) * sum;
}

// sum_n (-m)^n / (n+k)!: F13 = Ts^2 * series(2), F23 = Ts * series(1).
double seriesExponentialTail(double m, int k) {
  double sum = 0.0;
  double minus_m_power = 1.0;
  for (int n = 0; n < kSeriesTerms; ++n) {
    sum += minus_m_power * kInverseFactorial[n + k];
    minus_m_power *= -m;
  }
  return sum;
}

SingerAxisMatrix processNoiseSeries(double Ts, double alpha, double sigma_a) {
  constexpr std::array<int, 3> kOrder = {2, 1, 0};  // power of t leading each f_i
  const double m = alpha * Ts;
  const double intensity = 2.0 * alpha * sigma_a * sigma_a;
  SingerAxisMatrix Q;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j)
      Q(i, j) = Q(j, i) = intensity * seriesIntegralOfProduct(Ts, m, kOrder[i], kOrder[j]);
  return Q;
}

// Closed forms of equations.md section 1 (q12 and q23 in their factored, squared forms).
SingerAxisMatrix processNoiseClosedForm(double Ts, double alpha, double sigma_a) {
  const double m = alpha * Ts;
  const double sqrt_l = std::exp(-m);
  const double l = sqrt_l * sqrt_l;
  const double a2 = alpha * alpha;
  const double a3 = a2 * alpha;
  const double a4 = a2 * a2;
  const double q11 = 1.0 - l + 2.0 * m + (2.0 / 3.0) * m * m * m - 2.0 * m * m - 4.0 * m * sqrt_l;
  const double q12 = alpha * (m - 1.0 + sqrt_l) * (m - 1.0 + sqrt_l);
  const double q13 = a2 * (1.0 - l - 2.0 * m * sqrt_l);
  const double q22 = a2 * (4.0 * sqrt_l - 3.0 - l + 2.0 * m);
  const double q23 = a3 * (1.0 - sqrt_l) * (1.0 - sqrt_l);
  const double q33 = a4 * (1.0 - l);
  SingerAxisMatrix Q;
  Q << q11, q12, q13,  //
      q12, q22, q23,   //
      q13, q23, q33;
  return (sigma_a * sigma_a / a4) * Q;
}

TargetMatrix blockDiagonal(const SingerAxisMatrix& axis) {
  TargetMatrix out = TargetMatrix::Zero();
  out.topLeftCorner<3, 3>() = axis;
  out.bottomRightCorner<3, 3>() = axis;
  return out;
}

}  // namespace

SingerAxisMatrix singerAxisTransition(double Ts, double alpha) {
  if (!validInputs(Ts, alpha, 0.0)) return nanAxisMatrix();
  const double m = alpha * Ts;
  double f13 = 0.0;
  double f23 = 0.0;
  if (m < kSingerSeriesThreshold) {
    f13 = Ts * Ts * seriesExponentialTail(m, 2);
    f23 = Ts * seriesExponentialTail(m, 1);
  } else {
    f13 = (std::exp(-m) + m - 1.0) / (alpha * alpha);
    f23 = -std::expm1(-m) / alpha;
  }
  SingerAxisMatrix F;
  F << 1.0, Ts, f13,  //
      0.0, 1.0, f23,  //
      0.0, 0.0, std::exp(-m);
  return F;
}

SingerAxisMatrix singerAxisProcessNoise(double Ts, double alpha, double sigma_a) {
  if (!validInputs(Ts, alpha, sigma_a)) return nanAxisMatrix();
  if (alpha * Ts < kSingerSeriesThreshold) return processNoiseSeries(Ts, alpha, sigma_a);
  return processNoiseClosedForm(Ts, alpha, sigma_a);
}

TargetMatrix singerTransition(double Ts, double alpha) {
  return blockDiagonal(singerAxisTransition(Ts, alpha));
}

TargetMatrix singerProcessNoise(double Ts, double alpha, double sigma_a) {
  return blockDiagonal(singerAxisProcessNoise(Ts, alpha, sigma_a));
}

}  // namespace standoff::tracking
