#pragma once
// Extended Kalman filter of one UAV on the Singer target model with MTIR measurements
// (paper eqs 15-22, with the azimuth innovation wrapped as equations.md section 2 requires).
//
// predict() and update() use fixed-size Eigen types only: no heap allocation.
#include <string>

#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::tracking {

struct EkfOptions {
  // Filter period [s] (paper Table 1: 0.5).
  double Ts = 0.5;
  // Singer manoeuvre rate 1/tau [1/s] (paper Table 1: 0.6).
  double alpha = 0.6;
  // Singer acceleration standard deviation [m/s^2] (paper Table 1: 0.66).
  double sigma_a = 0.66;
  // Prior standard deviation of each velocity component at initialisation [m/s]; the prior
  // mean is zero because a single range/azimuth return says nothing about motion.
  double init_velocity_sigma_mps = 10.0;
  // Prior standard deviation of each acceleration component at initialisation [m/s^2].
  double init_acceleration_sigma_mps2 = 2.0;
  // Chi-square gate on the NIS: 0 disables it; otherwise the probability mass kept (e.g.
  // 0.9999 gives a threshold of -2 ln(1 - p) = 18.4 for 2 degrees of freedom).
  double gate_probability = 0.0;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

enum class UpdateStatus {
  Accepted,           // measurement absorbed
  RejectedNonFinite,  // NaN/inf in z, uav_pos or R: state and covariance untouched
  RejectedByGate,     // NIS above the gate threshold: state and covariance untouched
  Initialised,        // first valid measurement: the track was created from it
};

const char* toString(UpdateStatus status);

// Chi-square quantile for 2 degrees of freedom, closed form -2 ln(1 - p).
double chiSquare2DofQuantile(double probability);

class Ekf {
 public:
  // Throws std::invalid_argument if options.validate() fails (construction only).
  explicit Ekf(const EkfOptions& options);

  bool initialised() const { return initialised_; }

  // One Ts step: x = F x, P = F P F^T + Q. No-op before initialisation.
  void predict();

  // Measurement update; the first valid call initialises the track instead (polar to
  // Cartesian position with covariance J R J^T, zero velocity/acceleration with the prior
  // sigmas of the options).
  UpdateStatus update(const Measurement& z, const Eigen::Vector2d& uav_pos,
                      const Eigen::Matrix2d& R);

  // Forgets the track; the next update initialises again.
  void reset();
  // Replaces the estimate (and marks the track initialised): for a multiple-model filter that
  // mixes this EKF's estimate with its other models' before each step.
  void assign(const Track& track);

  const TargetVector& state() const { return x_; }
  const TargetMatrix& covariance() const { return P_; }
  Track track() const { return Track{x_, P_}; }
  // NIS nu^T S^-1 nu of the last update that reached the gate (accepted or gated); NaN before
  // the first such update.
  double lastNis() const { return last_nis_; }
  // Gate threshold on the NIS (+inf when the gate is disabled).
  double gateThreshold() const { return gate_threshold_; }

  const EkfOptions& options() const { return options_; }
  const TargetMatrix& transition() const { return F_; }
  const TargetMatrix& processNoise() const { return Q_; }

 private:
  void initialise(const Measurement& z, const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R);

  EkfOptions options_;
  TargetMatrix F_;
  TargetMatrix Q_;
  double gate_threshold_;
  bool initialised_ = false;
  TargetVector x_ = TargetVector::Zero();
  TargetMatrix P_ = TargetMatrix::Identity();
  double last_nis_;
};

}  // namespace standoff::tracking
