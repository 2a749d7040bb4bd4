// RoadMap: validation, arc lengths, pointAt, projection and the nearest-lane queries on
// synthetic roads (a straight, a curve, a junction).
#include "tracking/road_map.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace standoff::tracking {
namespace {

RoadLane straightLane(const std::string& id, Eigen::Vector2d a, Eigen::Vector2d b) {
  RoadLane lane;
  lane.id = id;
  lane.points = {a, b};
  return lane;
}

RoadLane arcLane(const std::string& id, Eigen::Vector2d centre, double radius, double from,
                 double to, int pieces) {
  RoadLane lane;
  lane.id = id;
  for (int i = 0; i <= pieces; ++i) {
    const double phi = from + (to - from) * i / pieces;
    lane.points.push_back(centre + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
  }
  return lane;
}

TEST(RoadMap, StraightLaneHasItsLengthAndPointsAlongIt) {
  RoadMap map({straightLane("a", {0, 0}, {100, 0})}, {});
  EXPECT_DOUBLE_EQ(map.lane(0).length_m, 100.0);
  const LanePose pose = map.pointAt(0, 30.0);
  EXPECT_NEAR(pose.position.x(), 30.0, 1e-12);
  EXPECT_NEAR(pose.tangent.x(), 1.0, 1e-12);
  // Beyond either end the end segment extends.
  EXPECT_NEAR(map.pointAt(0, 110.0).position.x(), 110.0, 1e-12);
  EXPECT_NEAR(map.pointAt(0, -5.0).position.x(), -5.0, 1e-12);
}

TEST(RoadMap, CurveArcLengthApproachesTheCircle) {
  RoadMap map({arcLane("c", {0, 0}, 100.0, 0.0, M_PI / 2, 90)}, {});
  EXPECT_NEAR(map.lane(0).length_m, 100.0 * M_PI / 2, 0.02);
  const LanePose mid = map.pointAt(0, map.lane(0).length_m / 2);
  EXPECT_NEAR(mid.position.norm(), 100.0, 0.05);
  EXPECT_NEAR(mid.tangent.dot(mid.position.normalized()), 0.0, 0.02);  // tangent to the circle
}

TEST(RoadMap, ProjectionGivesArcPositionAndSignedLateralOffset) {
  RoadMap map({straightLane("a", {0, 0}, {100, 0})}, {});
  const LaneMatch left = map.project(0, {40, 2});
  EXPECT_NEAR(left.s, 40.0, 1e-12);
  EXPECT_NEAR(left.lateral, 2.0, 1e-12);
  EXPECT_NEAR(left.distance, 2.0, 1e-12);
  EXPECT_NEAR(map.project(0, {40, -3}).lateral, -3.0, 1e-12);
}

TEST(RoadMap, JunctionCandidatesAreSortedBestPerLane) {
  // An approach, a straight and a left-turn internal lane, and the two exits.
  std::vector<RoadLane> lanes = {
      straightLane("in", {0, 0}, {100, 0}), straightLane(":j_s", {100, 0}, {110, 0}),
      arcLane(":j_l", {100, 10}, 10.0, -M_PI / 2, 0.0, 8), straightLane("east", {110, 0}, {300, 0}),
      straightLane("north", {110, 10}, {110, 300})};
  lanes[0].successors = {1, 2};
  lanes[1].successors = {3};
  lanes[2].successors = {4};
  lanes[1].internal = lanes[2].internal = true;
  lanes[0].end_junction = 0;
  RoadMap map(std::move(lanes), {RoadJunction{{105, 0}, true}});
  LaneMatch out[8];
  const int n = map.candidates({104, -1}, 15.0, out, 8);
  ASSERT_GE(n, 4);
  for (int i = 1; i < n; ++i) EXPECT_LE(out[i - 1].distance, out[i].distance);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) EXPECT_NE(out[i].lane, out[j].lane);
  EXPECT_EQ(out[0].lane, map.findLane(":j_s"));
  EXPECT_TRUE(map.junctions()[0].traffic_light);
  // A full list keeps the nearest.
  LaneMatch two[2];
  ASSERT_EQ(map.candidates({104, -1}, 15.0, two, 2), 2);
  EXPECT_EQ(two[0].lane, out[0].lane);
  EXPECT_EQ(two[1].lane, out[1].lane);
  EXPECT_EQ(map.nearest({104, -1}, 15.0).lane, out[0].lane);
  EXPECT_EQ(map.nearest({104, 500}, 15.0).lane, -1);
}

TEST(RoadMap, InvalidLanesAreRefusedByName) {
  auto expectRefused = [](RoadLane lane, const std::string& what) {
    try {
      RoadMap map({std::move(lane)}, {});
      FAIL() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'bad'"), std::string::npos) << e.what();
    }
  };
  RoadLane one = straightLane("bad", {0, 0}, {0, 0});
  expectRefused(one, "a single distinct point");
  RoadLane nan = straightLane("bad", {0, 0}, {NAN, 0});
  expectRefused(nan, "a NaN point");
  RoadLane speed = straightLane("bad", {0, 0}, {1, 0});
  speed.speed_limit_mps = 0;
  expectRefused(speed, "zero speed limit");
  RoadLane width = straightLane("bad", {0, 0}, {1, 0});
  width.width_m = -1;
  expectRefused(width, "negative width");
  RoadLane next = straightLane("bad", {0, 0}, {1, 0});
  next.successors = {3};
  expectRefused(next, "successor out of range");
  RoadLane junction = straightLane("bad", {0, 0}, {1, 0});
  junction.end_junction = 0;
  expectRefused(junction, "junction out of range");
  RoadLane priority = straightLane("bad", {0, 0}, {1, 0});
  priority.successors = {0};
  priority.link_priority = {LinkPriority::Minor, LinkPriority::Major};
  expectRefused(priority, "a link priority without its successor");
}

TEST(RoadMap, NearestMatchesBruteForceOnManyLanes) {
  // A random tangle of short polylines: the grid must agree with checking every lane.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2000.0), step(-40.0, 40.0);
  std::vector<RoadLane> lanes;
  for (int i = 0; i < 2000; ++i) {
    RoadLane lane;
    lane.id = "l" + std::to_string(i);
    Eigen::Vector2d p(u(rng), u(rng));
    for (int k = 0; k < 4; ++k, p += Eigen::Vector2d(step(rng), step(rng)))
      lane.points.push_back(p);
    lanes.push_back(std::move(lane));
  }
  RoadMap map(std::move(lanes), {});
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d p(u(rng), u(rng));
    double brute = 1e18;
    int brute_lane = -1;
    for (int l = 0; l < map.laneCount(); ++l) {
      const LaneMatch m = map.project(l, p);
      if (m.distance < brute) brute = m.distance, brute_lane = l;
    }
    const LaneMatch m = map.nearest(p, 60.0);
    if (brute > 60.0) {
      EXPECT_EQ(m.lane, -1);
    } else {
      ASSERT_NE(m.lane, -1);
      EXPECT_NEAR(m.distance, brute, 1e-9);
      if (m.lane != brute_lane) {
        EXPECT_NEAR(map.project(m.lane, p).distance, brute, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace standoff::tracking
