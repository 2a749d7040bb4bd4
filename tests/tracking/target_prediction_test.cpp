#include "tracking/target_prediction.h"

#include <gtest/gtest.h>

#include "tracking/singer_model.h"

namespace standoff::tracking {
namespace {

TEST(PredictTargetPositions, FirstColumnIsTheCurrentPosition) {
  TargetVector x;
  x << 10, 2, 0, -5, 1, 0;
  Eigen::Matrix2Xd out(2, 5);
  predictTargetPositions(x, singerTransition(0.5, 0.6), out);
  EXPECT_EQ(out.col(0), Eigen::Vector2d(10, -5));
}

TEST(PredictTargetPositions, ConstantVelocityTargetMovesLinearly) {
  TargetVector x;
  x << 0, 4, 0, 0, -3, 0;  // no acceleration: Singer F keeps velocity exactly
  const auto positions = predictTargetPositions(x, singerTransition(0.5, 0.6), 10);
  ASSERT_EQ(positions.size(), 11u);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(positions[k].x(), 4 * 0.5 * k, 1e-12);
    EXPECT_NEAR(positions[k].y(), -3 * 0.5 * k, 1e-12);
  }
}

TEST(PredictTargetPositions, MatchesRepeatedTransition) {
  TargetVector x;
  x << 1, 2, 0.5, 3, -1, -0.2;
  const TargetMatrix F = singerTransition(0.5, 0.6);
  const auto positions = predictTargetPositions(x, F, 4);
  TargetVector expected = x;
  for (int k = 0; k < 4; ++k) expected = F * expected;
  EXPECT_NEAR(positions[4].x(), expected(0), 1e-12);
  EXPECT_NEAR(positions[4].y(), expected(3), 1e-12);
}

TEST(PredictTargetPositions, NegativeHorizonGivesNothing) {
  EXPECT_TRUE(predictTargetPositions(TargetVector::Zero(), TargetMatrix::Identity(), -1).empty());
}

}  // namespace
}  // namespace standoff::tracking
