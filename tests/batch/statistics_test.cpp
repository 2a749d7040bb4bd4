#include "batch/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace standoff::batch {
namespace {

TEST(StudentT, QuantilesMatchPublishedTables) {
  // Two-sided 95 % critical values from any t table.
  EXPECT_NEAR(studentTQuantile(0.95, 1), 12.7062, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 2), 4.3027, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 3), 3.1824, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 10), 2.2281, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.95, 30), 2.0423, 1e-4);
  EXPECT_NEAR(studentTQuantile(0.99, 5), 4.0321, 1e-4);
}

TEST(StudentT, QuantileApproachesNormalForLargeDof) {
  EXPECT_NEAR(studentTQuantile(0.95, 100000), 1.95996, 1e-4);
}

TEST(StudentT, CdfIsSymmetricAndHalfAtZero) {
  EXPECT_NEAR(studentTCdf(0.0, 4), 0.5, 1e-15);
  EXPECT_NEAR(studentTCdf(1.3, 4) + studentTCdf(-1.3, 4), 1.0, 1e-14);
  // One dof is the Cauchy distribution: F(1) = 0.75 exactly.
  EXPECT_NEAR(studentTCdf(1.0, 1), 0.75, 1e-13);
}

TEST(MeanWithInterval, MatchesHandComputedValues) {
  // mean 4, sample variance ((-2)^2 + 0 + 2^2) / 2 = 4, s = 2, half = 4.3027 * 2 / sqrt(3).
  const MeanInterval m = meanWithInterval({2.0, 4.0, 6.0});
  EXPECT_EQ(m.n, 3);
  EXPECT_DOUBLE_EQ(m.mean, 4.0);
  EXPECT_DOUBLE_EQ(m.stddev, 2.0);
  ASSERT_TRUE(m.lower && m.upper);
  EXPECT_NEAR(*m.lower, 4.0 - 4.302653 * 2.0 / std::sqrt(3.0), 1e-5);
  EXPECT_NEAR(*m.upper, 4.0 + 4.302653 * 2.0 / std::sqrt(3.0), 1e-5);
}

TEST(MeanWithInterval, OneSampleHasNoInterval) {
  const MeanInterval m = meanWithInterval({7.5});
  EXPECT_EQ(m.n, 1);
  EXPECT_DOUBLE_EQ(m.mean, 7.5);
  EXPECT_FALSE(m.lower.has_value());
  EXPECT_FALSE(m.upper.has_value());
}

TEST(MeanWithInterval, NoSamplesGiveZeroCount) {
  const MeanInterval m = meanWithInterval({});
  EXPECT_EQ(m.n, 0);
  EXPECT_FALSE(m.lower.has_value());
}

TEST(PairedDifference, IsTheIntervalOfPerPairDifferences) {
  // Differences 1, 2, 3, 6: mean 3, s^2 = (4 + 1 + 0 + 9) / 3 = 14/3, t(0.95, 3) = 3.1824.
  const MeanInterval d = pairedDifference({11, 12, 13, 16}, {10, 10, 10, 10});
  EXPECT_EQ(d.n, 4);
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_NEAR(d.stddev, std::sqrt(14.0 / 3.0), 1e-12);
  ASSERT_TRUE(d.lower.has_value());
  EXPECT_NEAR(*d.lower, 3.0 - 3.182446 * std::sqrt(14.0 / 3.0) / 2.0, 1e-5);
}

TEST(PairedDifference, IgnoresTheCommonOffsetBetweenRuns) {
  // Large between-run spread, constant per-run difference: the paired interval is a point.
  const MeanInterval d = pairedDifference({101, 502, 903}, {100, 501, 902});
  EXPECT_NEAR(d.mean, 1.0, 1e-12);
  EXPECT_NEAR(d.stddev, 0.0, 1e-12);
}

TEST(PairedDifference, RejectsUnequalSizes) {
  EXPECT_THROW(pairedDifference({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace standoff::batch
