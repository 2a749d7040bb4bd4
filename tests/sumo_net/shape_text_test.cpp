#include "sumo_net/shape_text.h"

#include <gtest/gtest.h>

namespace standoff::sumo_net {
namespace {

TEST(ParseShape, ReadsPointPairs) {
  std::vector<Eigen::Vector2d> points;
  ASSERT_TRUE(parseShape("0.00,-4.80 98.50,2.25", &points));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[1].x(), 98.5);
  EXPECT_DOUBLE_EQ(points[1].y(), 2.25);
}

TEST(ParseShape, DropsZAndToleratesExtraSpaces) {
  std::vector<Eigen::Vector2d> points;
  ASSERT_TRUE(parseShape(" 1,2,3   4,5,6 ", &points));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].y(), 2.0);
  EXPECT_DOUBLE_EQ(points[1].x(), 4.0);
}

TEST(ParseShape, RejectsMalformedPoints) {
  std::vector<Eigen::Vector2d> points;
  EXPECT_FALSE(parseShape("1,2 3", &points));
  EXPECT_FALSE(parseShape("1,x", &points));
  EXPECT_FALSE(parseShape("1,2,3,4", &points));
}

TEST(ParseBoundary, ReadsFourNumbersAndRejectsThree) {
  std::array<double, 4> b{};
  ASSERT_TRUE(parseBoundary("-10.00,-5.00,190.00,95.00", &b));
  EXPECT_DOUBLE_EQ(b[0], -10.0);
  EXPECT_DOUBLE_EQ(b[3], 95.0);
  EXPECT_FALSE(parseBoundary("1,2,3", &b));
}

}  // namespace
}  // namespace standoff::sumo_net
