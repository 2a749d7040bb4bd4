#pragma once
// Test helper: a target simulated from the Singer model itself, so that a filter with the
// same model should be statistically consistent.
#include <random>

#include <Eigen/Cholesky>

#include "tracking/singer_model.h"
#include "tracking/types.h"

namespace standoff::tracking::test {

class SingerTruth {
 public:
  SingerTruth(double Ts, double alpha, double sigma_a, const TargetVector& x0)
      : F_(singerTransition(Ts, alpha)),
        noise_factor_(Eigen::LLT<TargetMatrix>(singerProcessNoise(Ts, alpha, sigma_a)).matrixL()),
        x_(x0) {}

  // x <- F x + L n with n ~ N(0, I) and L L^T = Q.
  void step(std::mt19937_64& rng) {
    TargetVector n;
    for (int i = 0; i < 6; ++i) n(i) = normal_(rng);
    x_ = F_ * x_ + noise_factor_ * n;
  }

  const TargetVector& state() const { return x_; }

 private:
  TargetMatrix F_;
  TargetMatrix noise_factor_;
  TargetVector x_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace standoff::tracking::test
