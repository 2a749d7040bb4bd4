// The aircraft's wind estimate from its own wind triangle.
#include "guidance/wind_estimator.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace standoff::guidance {
namespace {

TEST(WindEstimatorTest, FirstSampleIsTakenAsTheEstimate) {
  WindEstimator estimator(0.5, 10.0);
  EXPECT_EQ(estimator.estimate(), Eigen::Vector2d::Zero());
  estimator.update(Eigen::Vector2d(45.0, 3.0), Eigen::Vector2d(40.0, 0.0));
  EXPECT_NEAR((estimator.estimate() - Eigen::Vector2d(5.0, 3.0)).norm(), 0.0, 1e-12);
}

TEST(WindEstimatorTest, StepResponseHasTheTimeConstant) {
  WindEstimator estimator(0.5, 10.0);
  estimator.update(Eigen::Vector2d(40.0, 0.0), Eigen::Vector2d(40.0, 0.0));  // calm
  // The wind steps to (0, 8): after tau the estimate has gone 1 - 1/e of the way.
  for (int i = 0; i < 20; ++i)
    estimator.update(Eigen::Vector2d(40.0, 8.0), Eigen::Vector2d(40.0, 0.0));
  EXPECT_NEAR(estimator.estimate().y(), 8.0 * (1.0 - std::exp(-1.0)), 1e-9);
}

TEST(WindEstimatorTest, GustsAverageOutAndTheMeanRemains) {
  WindEstimator estimator(0.5, 10.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gust(0.0, 2.0);
  const Eigen::Vector2d mean(-6.0, 4.0);
  double worst_late = 0;
  for (int i = 0; i < 2000; ++i) {
    const double heading = 0.01 * i;  // circling: the air velocity turns
    const Eigen::Vector2d air = 40.0 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    estimator.update(air + mean + Eigen::Vector2d(gust(rng), gust(rng)), air);
    if (i > 200) worst_late = std::max(worst_late, (estimator.estimate() - mean).norm());
  }
  // White gusts of 2 m/s through a gain of 1 - exp(-0.05): std 2 sqrt(g / (2 - g)) = 0.44 m/s
  // per axis; the worst of 1800 correlated samples stays under 4 such deviations.
  EXPECT_LT(worst_late, 1.8);
}

TEST(WindEstimatorTest, KnowledgeSplitsTheWindNowIntoTheMeanAndTheGust) {
  WindEstimator estimator(0.5, 10.0);
  const Eigen::Vector2d air(40.0, 0.0);
  for (int i = 0; i < 400; ++i) estimator.update(air + Eigen::Vector2d(3.0, -2.0), air);
  estimator.update(air + Eigen::Vector2d(5.0, -2.0), air);  // a 2 m/s gust along x
  EXPECT_NEAR((estimator.latest() - Eigen::Vector2d(5.0, -2.0)).norm(), 0.0, 1e-12);
  const WindKnowledge k = estimator.knowledge(0.8);
  EXPECT_NEAR((k.now() - estimator.latest()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((k.mean - estimator.estimate()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(k.gust.x(), 2.0 * std::exp(-0.05), 1e-9);  // the mean moved by 1 - exp(-0.05)
  EXPECT_NEAR((k.ahead(3) - (k.mean + 0.512 * k.gust)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace standoff::guidance
