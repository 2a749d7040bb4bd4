#pragma once
// What one aircraft knows of the wind: the difference between its velocity over the ground
// (satellite navigation) and its air velocity (airspeed along the heading), smoothed so that the
// gusts average out and the mean wind remains. The smoother is the steady-state Kalman filter of
// a slowly wandering wind seen through white gust noise: an exponential average with time
// constant tau. The guidance laws predict and compensate with this estimate, never with the
// true wind.
#include <Eigen/Core>

namespace standoff::guidance {

class WindEstimator {
 public:
  // period_s: the update period; time_constant_s: the averaging time (> 0).
  WindEstimator(double period_s, double time_constant_s);

  // One sample of the wind triangle; the first sample is taken as the estimate.
  void update(const Eigen::Vector2d& ground_velocity, const Eigen::Vector2d& air_velocity);
  const Eigen::Vector2d& estimate() const { return estimate_; }

 private:
  double gain_;
  bool started_ = false;
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
};

}  // namespace standoff::guidance
