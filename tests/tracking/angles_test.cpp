#include "tracking/angles.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace standoff::tracking {
namespace {

TEST(WrapAngle, KeepsAnglesAlreadyInRange) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(1.0), 1.0);
  EXPECT_DOUBLE_EQ(wrapAngle(-3.0), -3.0);
}

TEST(WrapAngle, MapsPlusAndMinusPiToPlusPi) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
}

TEST(WrapAngle, RemovesWholeTurns) {
  EXPECT_NEAR(wrapAngle(3 * kPi + 0.25), -kPi + 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(-7 * kTwoPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(1e6), std::remainder(1e6, kTwoPi), 1e-9);
}

TEST(WrapAngle, ResultAlwaysInHalfOpenInterval) {
  for (double a = -50.0; a <= 50.0; a += 0.0137) {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
  }
}

TEST(WrapAngle, MatchesTheVectorWrapExample) {
  const auto ex = test::loadJson("vectors/radar_fusion_vectors.json")["radar"]["wrap_example"];
  const double raw = ex["z"][1].get<double>() - ex["h_pred"][1].get<double>();
  EXPECT_NEAR(raw, ex["raw_innovation"][1].get<double>(), 1e-12);
  EXPECT_NEAR(wrapAngle(raw), ex["wrapped_innovation"][1].get<double>(), 1e-12);
}

TEST(Angles, DegreesConvertToRadians) { EXPECT_DOUBLE_EQ(degToRad(180.0), kPi); }

}  // namespace
}  // namespace standoff::tracking
