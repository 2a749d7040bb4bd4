#include <fstream>

#include <gtest/gtest.h>

#include "cosim/traffic_source.h"

namespace standoff::cosim {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& csv) {
  try {
    makeTrajectorySource(writeTemp("bad.csv", csv));
  } catch (const TrafficInputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectorySource, InterpolatesPositionsAndDerivesVelocity) {
  auto src = makeTrajectorySource(writeTemp("line.csv", "t,x,y\n0,0,0\n1,10,0\n2,10,10\n"));
  src->start();
  EXPECT_DOUBLE_EQ(src->current().position.x(), 0);
  const TargetTruth& a = src->advance(0.5);
  EXPECT_NEAR(a.position.x(), 5, 1e-12);
  EXPECT_NEAR(a.velocity.x(), 10, 1e-12);
  const TargetTruth& b = src->advance(1.0);
  EXPECT_NEAR(b.position.y(), 5, 1e-12);
  EXPECT_NEAR(b.heading_rad, M_PI / 2, 1e-12);
  EXPECT_EQ(src->driveEnd(), DriveEnd::Running);
  src->advance(1.0);
  EXPECT_EQ(src->driveEnd(), DriveEnd::Arrived);
}

TEST(TrajectorySource, UsesGivenSpeedAndHeading) {
  auto src =
      makeTrajectorySource(writeTemp("kin.csv", "t,x,y,speed,heading\n0,0,0,3,0.5\n1,1,1,5,0.5\n"));
  src->start();
  const TargetTruth& a = src->advance(0.5);
  EXPECT_NEAR(a.speed_mps, 4, 1e-12);
  EXPECT_NEAR(a.velocity.x(), 4 * std::cos(0.5), 1e-12);
}

TEST(TrajectorySource, RejectsNaNNonMonotonicAndMalformedRows) {
  EXPECT_NE(errorOf("t,x,y\n0,0,0\n1,nan,0\n").find(":3:"), std::string::npos);
  EXPECT_NE(errorOf("t,x,y\n0,0,0\n1,1,0\n1,2,0\n").find("increase"), std::string::npos);
  EXPECT_NE(errorOf("t,x,y\n0,0,0\n1,abc,0\n").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("t,x,y\n0,0,0\n").find("at least two"), std::string::npos);
  EXPECT_NE(errorOf("a,b,c\n0,0,0\n").find("header"), std::string::npos);
}

TEST(TrajectorySource, MissingFileIsNamed) {
  try {
    makeTrajectorySource("/nonexistent/trajectory.csv");
    FAIL();
  } catch (const TrafficInputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/trajectory.csv"), std::string::npos);
  }
}

TEST(TrajectorySource, ClockIsAnExactStepCountNotASum) {
  auto src = makeTrajectorySource(writeTemp("long.csv", "t,x,y\n0,0,0\n5000,5000,0\n"));
  src->start();
  for (int k = 0; k < 10000; ++k) src->advance(0.1);
  // Summing 0.1 ten thousand times gives 1000.0000000001588; 10000 * 0.1 is exactly 1000.
  EXPECT_EQ(src->current().t, 1000.0);
}

TEST(TrajectorySource, TimesOrCoordinatesBeyondDoublePrecisionAreRefused) {
  // At t ~ 1e17 s, t + 0.5 == t: the replay would never advance.
  EXPECT_NE(errorOf("t,x,y\n1e17,0,0\n1.0000000000000001e17,1,0\n").find("1e9 s"),
            std::string::npos);
  EXPECT_NE(errorOf("t,x,y\n0,2e7,0\n1,2e7,1\n").find("1e7 m"), std::string::npos);
  EXPECT_NE(errorOf("t,x,y\n0,0,-3e7\n1,0,1\n").find("1e7 m"), std::string::npos);
  EXPECT_EQ(errorOf("t,x,y\n1e8,9e6,-9e6\n1.0000001e8,9e6,-9e6\n"), "");
}

}  // namespace
}  // namespace standoff::cosim
