#include "tracking/radar.h"

#include <cmath>
#include <stdexcept>

#include "tracking/angles.h"

namespace standoff::tracking {

std::string RadarOptions::validate() const {
  if (!std::isfinite(sigma_r_m) || sigma_r_m <= 0.0) return "sigma_r_m must be finite and > 0";
  if (!std::isfinite(sigma_phi_deg) || sigma_phi_deg <= 0.0)
    return "sigma_phi_deg must be finite and > 0";
  if (std::isnan(max_range_m) || max_range_m <= 0.0) return "max_range_m must be > 0 (or inf)";
  if (!(detection_probability >= 0.0 && detection_probability <= 1.0))
    return "detection_probability must be in [0, 1]";
  return {};
}

Eigen::Matrix2d radarNoiseCovariance(const RadarOptions& options) {
  const double sigma_phi_rad = degToRad(options.sigma_phi_deg);
  Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
  R(0, 0) = options.sigma_r_m * options.sigma_r_m;
  R(1, 1) = sigma_phi_rad * sigma_phi_rad;
  return R;
}

Eigen::Vector2d radarPrediction(const TargetVector& x, const Eigen::Vector2d& uav_pos) {
  const double dx = x(kPosX) - uav_pos.x();
  const double dy = x(kPosY) - uav_pos.y();
  return {std::hypot(dx, dy), std::atan2(dy, dx)};
}

Eigen::Matrix<double, 2, 6> radarJacobian(const TargetVector& x, const Eigen::Vector2d& uav_pos) {
  const double dx = x(kPosX) - uav_pos.x();
  const double dy = x(kPosY) - uav_pos.y();
  const double r2 = dx * dx + dy * dy;
  const double r = std::sqrt(r2);
  Eigen::Matrix<double, 2, 6> H = Eigen::Matrix<double, 2, 6>::Zero();
  H(0, kPosX) = dx / r;
  H(0, kPosY) = dy / r;
  H(1, kPosX) = -dy / r2;
  H(1, kPosY) = dx / r2;
  return H;
}

Eigen::Vector2d radarInnovation(const Measurement& z, const Eigen::Vector2d& h) {
  return {z.range_m - h(0), wrapAngle(z.azimuth_rad - h(1))};
}

Radar::Radar(const RadarOptions& options, std::uint64_t seed)
    : options_(options),
      noise_covariance_(radarNoiseCovariance(options)),
      sigma_phi_rad_(degToRad(options.sigma_phi_deg)),
      engine_(seed) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("RadarOptions: " + problem);
}

std::optional<Measurement> Radar::sample(const Eigen::Vector2d& target_pos,
                                         const Eigen::Vector2d& uav_pos) {
  // Draw everything first so the random stream does not depend on the outcome.
  const double detection_draw = uniform_(engine_);
  const double range_noise = options_.sigma_r_m * standard_normal_(engine_);
  const double azimuth_noise = sigma_phi_rad_ * standard_normal_(engine_);

  const Eigen::Vector2d delta = target_pos - uav_pos;
  const double true_range = delta.norm();
  if (!(true_range <= options_.max_range_m)) return std::nullopt;
  if (detection_draw >= options_.detection_probability) return std::nullopt;
  return Measurement{true_range + range_noise,
                     wrapAngle(std::atan2(delta.y(), delta.x()) + azimuth_noise)};
}

}  // namespace standoff::tracking
