#include "tracking/ekf.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "tracking/radar.h"
#include "tracking/singer_model.h"

namespace standoff::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool allFinite(const Measurement& z, const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R) {
  return std::isfinite(z.range_m) && std::isfinite(z.azimuth_rad) && uav_pos.allFinite() &&
         R.allFinite();
}

// Rounding makes F P F^T drift away from symmetry over many steps; averaging with the
// transpose removes that drift at the cost of a few additions.
void symmetrise(TargetMatrix& P) { P = 0.5 * (P + P.transpose()).eval(); }

}  // namespace

std::string EkfOptions::validate() const {
  if (!std::isfinite(Ts) || Ts <= 0.0) return "Ts must be finite and > 0";
  if (!std::isfinite(alpha) || alpha < 0.0) return "alpha must be finite and >= 0";
  if (!std::isfinite(sigma_a) || sigma_a < 0.0) return "sigma_a must be finite and >= 0";
  if (!std::isfinite(init_velocity_sigma_mps) || init_velocity_sigma_mps <= 0.0)
    return "init_velocity_sigma_mps must be finite and > 0";
  if (!std::isfinite(init_acceleration_sigma_mps2) || init_acceleration_sigma_mps2 <= 0.0)
    return "init_acceleration_sigma_mps2 must be finite and > 0";
  if (!(gate_probability >= 0.0 && gate_probability < 1.0))
    return "gate_probability must be in [0, 1) (0 disables the gate)";
  return {};
}

const char* toString(UpdateStatus status) {
  switch (status) {
    case UpdateStatus::Accepted:
      return "accepted";
    case UpdateStatus::RejectedNonFinite:
      return "rejected_non_finite";
    case UpdateStatus::RejectedByGate:
      return "rejected_by_gate";
    case UpdateStatus::Initialised:
      return "initialised";
  }
  return "unknown";
}

double chiSquare2DofQuantile(double probability) { return -2.0 * std::log1p(-probability); }

Ekf::Ekf(const EkfOptions& options)
    : options_(options),
      F_(singerTransition(options.Ts, options.alpha)),
      Q_(singerProcessNoise(options.Ts, options.alpha, options.sigma_a)),
      gate_threshold_(options.gate_probability > 0.0
                          ? chiSquare2DofQuantile(options.gate_probability)
                          : std::numeric_limits<double>::infinity()),
      last_nis_(kNaN) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("EkfOptions: " + problem);
}

void Ekf::reset() {
  initialised_ = false;
  x_.setZero();
  P_.setIdentity();
  last_nis_ = kNaN;
}

void Ekf::assign(const Track& track) {
  x_ = track.x;
  P_ = track.P;
  symmetrise(P_);
  initialised_ = true;
}

void Ekf::predict() {
  if (!initialised_) return;
  x_ = F_ * x_;
  P_ = F_ * P_ * F_.transpose() + Q_;
  symmetrise(P_);
}

void Ekf::initialise(const Measurement& z, const Eigen::Vector2d& uav_pos,
                     const Eigen::Matrix2d& R) {
  const double c = std::cos(z.azimuth_rad);
  const double s = std::sin(z.azimuth_rad);
  // Position covariance of the polar-to-Cartesian conversion, linearised: J R J^T with
  // J = d(position)/d(range, azimuth). At 500 m and 3.5 deg the neglected bias is < 1 m.
  Eigen::Matrix2d J;
  J << c, -z.range_m * s,  //
      s, z.range_m * c;
  const Eigen::Matrix2d position_covariance = J * R * J.transpose();

  x_.setZero();
  x_(kPosX) = uav_pos.x() + z.range_m * c;
  x_(kPosY) = uav_pos.y() + z.range_m * s;

  const double var_v = options_.init_velocity_sigma_mps * options_.init_velocity_sigma_mps;
  const double var_a =
      options_.init_acceleration_sigma_mps2 * options_.init_acceleration_sigma_mps2;
  P_.setZero();
  P_(kPosX, kPosX) = position_covariance(0, 0);
  P_(kPosX, kPosY) = P_(kPosY, kPosX) = position_covariance(0, 1);
  P_(kPosY, kPosY) = position_covariance(1, 1);
  P_(kPosX + 1, kPosX + 1) = P_(kPosY + 1, kPosY + 1) = var_v;
  P_(kPosX + 2, kPosX + 2) = P_(kPosY + 2, kPosY + 2) = var_a;
  initialised_ = true;
}

UpdateStatus Ekf::update(const Measurement& z, const Eigen::Vector2d& uav_pos,
                         const Eigen::Matrix2d& R) {
  if (!allFinite(z, uav_pos, R)) return UpdateStatus::RejectedNonFinite;
  if (!initialised_) {
    initialise(z, uav_pos, R);
    return UpdateStatus::Initialised;
  }

  const Eigen::Vector2d h = radarPrediction(x_, uav_pos);
  const Eigen::Matrix<double, 2, 6> H = radarJacobian(x_, uav_pos);
  const Eigen::Vector2d innovation = radarInnovation(z, h);
  const Eigen::Matrix<double, 6, 2> PHt = P_ * H.transpose();
  Eigen::Matrix2d S = H * PHt + R;
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::LLT<Eigen::Matrix2d> S_llt(S);
  // A non-finite or non-positive S (e.g. target exactly on the UAV) cannot be used; treat it
  // like a corrupt measurement rather than absorbing garbage.
  if (S_llt.info() != Eigen::Success || !innovation.allFinite())
    return UpdateStatus::RejectedNonFinite;

  const double nis = innovation.dot(S_llt.solve(innovation));
  if (!std::isfinite(nis)) return UpdateStatus::RejectedNonFinite;
  last_nis_ = nis;
  if (nis > gate_threshold_) return UpdateStatus::RejectedByGate;

  // K = P H^T S^-1, computed as (S^-1 (P H^T)^T)^T because S is symmetric.
  const Eigen::Matrix<double, 6, 2> K = S_llt.solve(PHt.transpose()).transpose();
  x_ += K * innovation;
  // Joseph form: stays positive semi-definite even with the rounding of a suboptimal K.
  const TargetMatrix I_KH = TargetMatrix::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
  symmetrise(P_);
  return UpdateStatus::Accepted;
}

}  // namespace standoff::tracking
