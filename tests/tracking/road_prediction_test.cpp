// Road-aware prediction and the hypothesis set's split / merge / prune, on the synthetic
// junction (approach "in", internal lanes straight / left / right, exits east / north / south).
#include "tracking/road_prediction.h"

#include <gtest/gtest.h>

#include "tracking/road_hypotheses.h"
#include "tracking/road_scenarios.h"

namespace standoff::tracking {
namespace {

RoadHypothesis movingOn(const RoadMap& map, const std::string& lane, double s, double v,
                        double weight = 1.0) {
  RoadHypothesis h;
  h.lane = map.findLane(lane);
  h.weight = weight;
  for (AlongEstimate& e : h.model) {
    e.x = AlongVector(s, v, 0);
    e.P = AlongVector(1, 0.1, 0.01).asDiagonal();
  }
  h.probability[kCruise] = 1.0;
  return h;
}

TEST(RoadPrediction, WithoutEvidenceTheCarGoesStraightOn) {
  auto map = test::junctionMap();
  RoadHypotheses none;
  EXPECT_EQ(likelySuccessor(*map, none, map->findLane("in")), map->findLane(":j_s"));
}

TEST(RoadPrediction, AfterASplitTheHeaviestBranchIsTaken) {
  auto map = test::junctionMap();
  RoadHypotheses hypotheses;
  hypotheses.add(movingOn(*map, ":j_l", 2, 6, 0.7));
  hypotheses.add(movingOn(*map, ":j_s", 2, 6, 0.3));
  EXPECT_EQ(likelySuccessor(*map, hypotheses, map->findLane("in")), map->findLane(":j_l"));
}

TEST(RoadPrediction, FollowsTheTurnAndItsSlowerLane) {
  auto map = test::junctionMap();
  RoadHypotheses hypotheses;
  hypotheses.add(movingOn(*map, ":j_l", 1, 6));
  RoadPredictionStart start;
  start.lane = map->findLane(":j_l");
  start.s = 1;
  start.v = 12;  // too fast for the turn's 6.5 m/s
  Eigen::Matrix2Xd positions(2, 17);
  predictAlongRoad(*map, hypotheses, start, RoadPredictionOptions{}, positions);
  // 8 s later the car is on the northern exit, not east of the junction.
  EXPECT_NEAR(positions(0, 16), 12.0, 1e-6);
  EXPECT_GT(positions(1, 16), 12.0);
  // And it slowed for the turn: less than 8 s at 12 m/s.
  EXPECT_LT(positions(1, 16), 12.0 + 8 * 12.0 - 10.0);
}

TEST(RoadPrediction, StoppedCarStays) {
  auto map = test::straightMap();
  RoadHypotheses hypotheses;
  RoadPredictionStart start;
  start.lane = map->findLane("east");
  start.s = 100;
  start.v = 3;
  start.stopped = true;
  Eigen::Matrix2Xd positions(2, 9);
  predictAlongRoad(*map, hypotheses, start, RoadPredictionOptions{}, positions);
  EXPECT_NEAR((positions.col(8) - positions.col(0)).norm(), 0.0, 1e-9);
}

TEST(RoadHypothesesSet, SplitsAtTheLaneEndIntoEverySuccessor) {
  auto map = test::junctionMap();
  RoadHypotheses set;
  set.add(movingOn(*map, "in", 603, 10));  // 3 m past the approach's end
  set.splitAtLaneEnds(*map, 1.0);
  ASSERT_EQ(set.size(), 3);
  double total = 0;
  for (int i = 0; i < set.size(); ++i) {
    EXPECT_TRUE(map->lane(set[i].lane).internal);
    EXPECT_NEAR(set[i].combined().x(0), 3.0, 1e-9);
    total += set[i].weight;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(RoadHypothesesSet, MergesTwinsAndPrunesTheWeakest) {
  auto map = test::straightMap();
  RoadHypotheses set;
  set.add(movingOn(*map, "east", 100.0, 10, 0.5));
  set.add(movingOn(*map, "east", 100.4, 10, 0.3));
  set.add(movingOn(*map, "west", 3900, -10, 1e-9));
  set.splitAtLaneEnds(*map, 1.0);  // no split, but the twins on "east" merge
  ASSERT_EQ(set.size(), 2);
  set.prune(4, 1e-4);
  ASSERT_EQ(set.size(), 1);
  EXPECT_NEAR(set[0].weight, 1.0, 1e-12);
  EXPECT_NEAR(set[0].combined().x(0), 100.15, 1e-9);
}

}  // namespace
}  // namespace standoff::tracking
