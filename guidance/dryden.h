#pragma once
// Dryden turbulence (MIL-F-8785C section 3.7, the low-altitude model, as MIL-HDBK-1797 also
// gives it): the horizontal gust components an aircraft flying at airspeed V sees, as coloured
// noise with Dryden's spectra, sampled exactly at a fixed period (no discretisation error in the
// samples' statistics).
//
// The aircraft fly in the plane, so only the two horizontal components exist here: u along the
// mean wind and v across it (the low-altitude model's axes; along x when there is no mean wind).
// The vertical gust is not modelled (the kinematic aircraft has no altitude dynamics).
#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "guidance/wind.h"

namespace standoff::guidance {

// The model's lowest and highest altitudes: below 10 ft its length scales vanish, above 1000 ft
// the medium/high-altitude model (a different table) applies.
inline constexpr double kDrydenMinAltitudeM = 3.048;
inline constexpr double kDrydenMaxAltitudeM = 304.8;

struct DrydenScales {
  double sigma_u = 0, sigma_v = 0;    // gust intensities, m/s
  double length_u = 1, length_v = 1;  // scale lengths, m
};

// Low altitude, h in ft: L_u = L_v = h / (0.177 + 0.000823 h)^1.2, sigma_w = 0.1 W20,
// sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, W20 = 15 / 30 / 45 kt. The altitude
// is clamped into [kDrydenMinAltitudeM, kDrydenMaxAltitudeM]; Turbulence::None gives zero sigmas.
DrydenScales drydenScales(Turbulence level, double altitude_m);
// L_u = L_v at the altitude (clamped as above), m: the scale length depends on the altitude
// alone, not on the severity.
double drydenScaleLengthM(double altitude_m);

// Dryden's one-sided power spectral densities, (m/s)^2 per rad/s, of the gusts met at airspeed
// V (Taylor's frozen field: time frequency omega = V x spatial frequency); each integrates to
// sigma^2 over omega in [0, inf):
//   Phi_u(omega) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
//   Phi_v(omega) = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v omega / V)^2) / (1 + (L_v omega / V)^2)^2
double drydenPsdU(double omega, const DrydenScales& scales, double airspeed_mps);
double drydenPsdV(double omega, const DrydenScales& scales, double airspeed_mps);

// One aircraft's gusts, (u, v), advanced one period at a time. u is the first-order shaping
// filter, v the second-order one (H_v(s) = (1 + sqrt(3) T s) / (1 + T s)^2, T = L_v / V), both
// discretised exactly (transition matrices and the noise covariance P - Phi P Phi^T of the
// stationary P) and started in their stationary distribution. The stream depends on the seed
// only, so every law's aircraft in one slot meet the same gusts.
class DrydenGust {
 public:
  DrydenGust(const DrydenScales& scales, double airspeed_mps, double period_s, uint64_t seed);

  const Eigen::Vector2d& gust() const { return gust_; }  // (u, v), m/s
  void advance();

 private:
  bool calm_;
  double u_retain_ = 0, u_drive_ = 0;  // u_{k+1} = u_retain u_k + u_drive n
  Eigen::Matrix2d v_transition_ = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d v_drive_ = Eigen::Matrix2d::Zero();  // Cholesky factor of the noise covariance
  Eigen::RowVector2d v_output_ = Eigen::RowVector2d::Zero();
  double u_ = 0;
  Eigen::Vector2d v_state_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d gust_ = Eigen::Vector2d::Zero();
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace standoff::guidance
