#include "guidance/dryden.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

namespace standoff::guidance {
namespace {

constexpr double kFeet = 0.3048;    // m per ft
constexpr double kKnot = 0.514444;  // m/s per kt

double windAt20ft(Turbulence level) {
  switch (level) {
    case Turbulence::Light:
      return 15.0 * kKnot;
    case Turbulence::Moderate:
      return 30.0 * kKnot;
    case Turbulence::Severe:
      return 45.0 * kKnot;
    case Turbulence::None:
      break;
  }
  return 0.0;
}

// The altitude in ft, clamped into the low-altitude model, and its 0.177 + 0.000823 h.
struct LowAltitude {
  double h_ft, base;
};
LowAltitude lowAltitude(double altitude_m) {
  const double h_ft = std::clamp(altitude_m, kDrydenMinAltitudeM, kDrydenMaxAltitudeM) / kFeet;
  return {h_ft, 0.177 + 0.000823 * h_ft};
}

}  // namespace

double drydenScaleLengthM(double altitude_m) {
  const LowAltitude a = lowAltitude(altitude_m);
  return a.h_ft / std::pow(a.base, 1.2) * kFeet;
}

DrydenScales drydenScales(Turbulence level, double altitude_m) {
  const double base = lowAltitude(altitude_m).base;
  DrydenScales s;
  s.length_u = s.length_v = drydenScaleLengthM(altitude_m);
  const double sigma_w = 0.1 * windAt20ft(level);
  s.sigma_u = s.sigma_v = sigma_w / std::pow(base, 0.4);
  return s;
}

double drydenPsdU(double omega, const DrydenScales& s, double airspeed_mps) {
  const double x = s.length_u * omega / airspeed_mps;
  return s.sigma_u * s.sigma_u * (2.0 * s.length_u / (M_PI * airspeed_mps)) / (1.0 + x * x);
}

double drydenPsdV(double omega, const DrydenScales& s, double airspeed_mps) {
  const double x = s.length_v * omega / airspeed_mps;
  const double d = 1.0 + x * x;
  return s.sigma_v * s.sigma_v * (s.length_v / (M_PI * airspeed_mps)) * (1.0 + 3.0 * x * x) /
         (d * d);
}

DrydenGust::DrydenGust(const DrydenScales& scales, double airspeed_mps, double period_s,
                       uint64_t seed)
    : calm_(!(scales.sigma_u > 0.0) && !(scales.sigma_v > 0.0)), engine_(seed) {
  if (calm_) return;
  const double h = period_s;
  // u: a Gauss-Markov process of time constant L_u / V and variance sigma_u^2, whose one-sided
  // PSD is exactly Phi_u.
  const double a_u = airspeed_mps / scales.length_u;
  u_retain_ = std::exp(-a_u * h);
  u_drive_ = scales.sigma_u * std::sqrt(1.0 - u_retain_ * u_retain_);

  // v: x1' = x2, x2' = -a^2 x1 - 2 a x2 + w (unit white noise), y = c (a^2 x1 + sqrt(3) a x2),
  // a = V / L_v, whose transfer function is c (1 + sqrt(3) s / a) / (1 + s / a)^2. Its
  // stationary covariance is diag(1 / (4 a^3), 1 / (4 a)), so var(y) = c^2 a: c = sigma_v /
  // sqrt(a).
  const double a = airspeed_mps / scales.length_v;
  const double e = std::exp(-a * h);
  v_transition_ << e * (1.0 + a * h), e * h, -e * a * a * h, e * (1.0 - a * h);
  const Eigen::Matrix2d stationary =
      Eigen::Vector2d(1.0 / (4.0 * a * a * a), 1.0 / (4.0 * a)).asDiagonal();
  const Eigen::Matrix2d noise = stationary - v_transition_ * stationary * v_transition_.transpose();
  v_drive_ = noise.llt().matrixL();
  v_output_ << a * a, std::sqrt(3.0) * a;
  v_output_ *= scales.sigma_v / std::sqrt(a);

  // Start in the stationary distribution: the first gust is as likely as any later one.
  u_ = scales.sigma_u * normal_(engine_);
  v_state_ = stationary.diagonal().cwiseSqrt().cwiseProduct(
      Eigen::Vector2d(normal_(engine_), normal_(engine_)));
  gust_ = Eigen::Vector2d(u_, v_output_ * v_state_);
}

void DrydenGust::advance() {
  if (calm_) return;
  u_ = u_retain_ * u_ + u_drive_ * normal_(engine_);
  const Eigen::Vector2d n(normal_(engine_), normal_(engine_));
  v_state_ = v_transition_ * v_state_ + v_drive_ * n;
  gust_ = Eigen::Vector2d(u_, v_output_ * v_state_);
}

}  // namespace standoff::guidance
