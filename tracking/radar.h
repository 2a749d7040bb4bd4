#pragma once
// MTIR radar (paper eqs 14, 21-22): range and azimuth of the target seen from a UAV, with
// Gaussian noise, an optional maximum range and an optional detection probability.
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::tracking {

struct RadarOptions {
  // Range noise standard deviation [m]. Paper UAV1: 5, UAV2: 7.5.
  double sigma_r_m = 5.0;
  // Azimuth noise standard deviation [DEGREES, as in the paper]; converted to radians once.
  // Paper UAV1: 3.5, UAV2: 2.0.
  double sigma_phi_deg = 3.5;
  // Targets farther than this give no return [m]. Default: unlimited.
  double max_range_m = std::numeric_limits<double>::infinity();
  // Probability that a target within range is detected, in [0, 1]. Default: always.
  double detection_probability = 1.0;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

// R = diag(sigma_r^2, sigma_phi^2) with sigma_phi converted from degrees to radians.
Eigen::Matrix2d radarNoiseCovariance(const RadarOptions& options);

// h(x) = (range, azimuth) of the target state x seen from uav_pos; azimuth = atan2(dy, dx).
Eigen::Vector2d radarPrediction(const TargetVector& x, const Eigen::Vector2d& uav_pos);

// H = dh/dx, written without dividing by dx (equations.md section 2).
Eigen::Matrix<double, 2, 6> radarJacobian(const TargetVector& x, const Eigen::Vector2d& uav_pos);

// Innovation z - h with the azimuth component wrapped to (-pi, pi].
Eigen::Vector2d radarInnovation(const Measurement& z, const Eigen::Vector2d& h);

class Radar {
 public:
  // Throws std::invalid_argument if options.validate() fails (construction only, never in
  // sample()). The same seed always gives the same sequence of samples.
  Radar(const RadarOptions& options, std::uint64_t seed);

  // A noisy (range, azimuth) of the target, or nullopt for a missed detection or a target
  // beyond max_range_m (the caller then runs predict only). Each call consumes one uniform
  // draw for the detection decision and then two normal draws, so the noise stream depends only
  // on the seed and the number of calls.
  std::optional<Measurement> sample(const Eigen::Vector2d& target_pos,
                                    const Eigen::Vector2d& uav_pos);

  const Eigen::Matrix2d& noiseCovariance() const { return noise_covariance_; }
  const RadarOptions& options() const { return options_; }

 private:
  RadarOptions options_;
  Eigen::Matrix2d noise_covariance_;
  double sigma_phi_rad_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> standard_normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace standoff::tracking
