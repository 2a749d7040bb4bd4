#include "guidance/wind_estimator.h"

#include <cmath>

namespace standoff::guidance {

WindEstimator::WindEstimator(double period_s, double time_constant_s)
    : gain_(1.0 - std::exp(-period_s / time_constant_s)) {}

void WindEstimator::update(const Eigen::Vector2d& ground_velocity,
                           const Eigen::Vector2d& air_velocity) {
  const Eigen::Vector2d sample = ground_velocity - air_velocity;
  latest_ = sample;
  if (!started_) {
    estimate_ = sample;
    started_ = true;
    return;
  }
  estimate_ += gain_ * (sample - estimate_);
}

}  // namespace standoff::guidance
