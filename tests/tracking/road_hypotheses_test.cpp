// RoadHypotheses::splitAtLaneEnds leaving a junction: the child on the exit lane is taken as
// speeding up (the free-flow model) when it is below the exit's limit.
#include "tracking/road_hypotheses.h"

#include <gtest/gtest.h>

#include "tracking/road_scenarios.h"

namespace standoff::tracking {
namespace {

// A cruising hypothesis at arc position s on `lane` at speed v.
RoadHypothesis cruising(const RoadMap& map, const char* lane, double s, double v) {
  RoadHypothesis h;
  h.lane = map.findLane(lane);
  h.weight = 1.0;
  for (AlongEstimate& e : h.model) {
    e.x = AlongVector(s, v, 0);
    e.P = AlongVector(1, 0.1, 0.01).asDiagonal();
  }
  h.probability[kCruise] = 0.8;
  h.probability[kStopped] = 0.2;
  return h;
}

RoadHypothesis splitOnce(const RoadMap& map, const RoadHypothesis& h, double exit_free_flow) {
  RoadHypotheses set;
  set.add(h);
  set.splitAtLaneEnds(map, 1.0, 0.0, kDefaultTurnSigmaRad, exit_free_flow);
  EXPECT_EQ(set.size(), 1);
  return set[0];
}

TEST(RoadHypothesesExit, ACarLeavingAJunctionBelowTheLimitIsTakenAsSpeedingUp) {
  auto map = test::junctionMap();  // ":j_l" (6.5 m/s) leads to "north" (13.89 m/s)
  const double turn_length = map->lane(map->findLane(":j_l")).length_m;
  const RoadHypothesis h = cruising(*map, ":j_l", turn_length + 0.5, 6.0);
  const RoadHypothesis boosted = splitOnce(*map, h, 0.6);
  EXPECT_EQ(boosted.lane, map->findLane("north"));
  EXPECT_NEAR(boosted.probability[kFreeFlow], 0.6, 1e-12);
  // The other models keep their ratio (0.8 : 0.2) in the rest.
  EXPECT_NEAR(boosted.probability[kCruise], 0.32, 1e-12);
  EXPECT_NEAR(boosted.probability[kStopped], 0.08, 1e-12);
  // Off, the probabilities pass through unchanged.
  const RoadHypothesis plain = splitOnce(*map, h, 0.0);
  EXPECT_NEAR(plain.probability[kFreeFlow], 0.0, 1e-12);
  EXPECT_NEAR(plain.probability[kCruise], 0.8, 1e-12);
}

TEST(RoadHypothesesExit, NoBoostAtTheLimitNorWhenEnteringTheJunction) {
  auto map = test::junctionMap();
  const double turn_length = map->lane(map->findLane(":j_l")).length_m;
  // Already at the exit's limit: nothing to speed up to.
  EXPECT_NEAR(
      splitOnce(*map, cruising(*map, ":j_l", turn_length + 0.5, 14.0), 0.6).probability[kFreeFlow],
      0.0, 1e-12);
  // From the approach into the junction's internal lanes: not a junction exit.
  RoadHypotheses set;
  set.add(cruising(*map, "in", map->lane(0).length_m + 0.5, 6.0));
  set.splitAtLaneEnds(*map, 1.0, 0.0, kDefaultTurnSigmaRad, 0.6);
  ASSERT_EQ(set.size(), 3);
  for (int i = 0; i < set.size(); ++i) EXPECT_NEAR(set[i].probability[kFreeFlow], 0.0, 1e-12);
}

}  // namespace
}  // namespace standoff::tracking
