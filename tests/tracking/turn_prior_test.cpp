// The turn prior on a junction cut the way SUMO cuts it: the left turn and the U-turn begin with
// a short straight internal piece, so only the path to the exit lane tells what they are.
#include "tracking/turn_prior.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracking/road_hypotheses.h"
#include "tracking/road_scenarios.h"

namespace standoff::tracking {
namespace {

// From the west into (0, 0): straight on to "east"; a left turn ":l0" (3 m straight) then
// ":l1" (a quarter circle) to "north"; a U-turn ":u0" (2 m straight) then ":u1" (a half circle)
// to "back", which runs west.
std::shared_ptr<const RoadMap> splitInternalLanesMap() {
  using test::arcPoints;
  using test::makeLane;
  return test::buildMap(
      {makeLane("in", {{-300, 0}, {0, 0}}),                                          // 0
       makeLane(":s", {{0, 0}, {12, 0}}, true),                                      // 1
       makeLane("east", {{12, 0}, {400, 0}}),                                        // 2
       makeLane(":l0", {{0, 0}, {3, 0}}, true),                                      // 3
       makeLane(":l1", arcPoints({3, 9}, 9.0, -M_PI / 2, 0.0, 12), true, 6.5),       // 4
       makeLane("north", {{12, 9}, {12, 400}}),                                      // 5
       makeLane(":u0", {{0, 0}, {2, 0}}, true),                                      // 6
       makeLane(":u1", arcPoints({2, 3.2}, 3.2, -M_PI / 2, M_PI / 2, 12), true, 4),  // 7
       makeLane("back", {{2, 6.4}, {-300, 6.4}})},                                   // 8
      {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {4, 5}, {0, 6}, {6, 7}, {7, 8}});
}

TEST(TurnPrior, MeasuresTheTurnToTheExitLaneNotToTheFirstInternalPiece) {
  auto map = splitInternalLanesMap();
  const int in = map->findLane("in");
  EXPECT_NEAR(turnAngle(*map, in, map->findLane(":s")), 0.0, 1e-9);
  EXPECT_NEAR(turnAngle(*map, in, map->findLane(":l0")), M_PI / 2, 0.01);
  EXPECT_NEAR(std::abs(turnAngle(*map, in, map->findLane(":u0"))), M_PI, 0.01);
}

TEST(TurnPrior, PrefersStraightOnThenTurnsThenTurningBack) {
  auto map = splitInternalLanesMap();
  int next[8];
  double weight[8];
  const int n = turnPrior(*map, map->findLane("in"), 1.0, 8, next, weight);
  ASSERT_EQ(n, 3);
  double total = 0, straight = 0, left = 0, back = 0;
  for (int i = 0; i < n; ++i) {
    total += weight[i];
    const std::string& id = map->lane(next[i]).id;
    (id == ":s" ? straight : id == ":l0" ? left : back) += weight[i];
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(left / straight, std::exp(-0.5 * M_PI * M_PI / 4), 0.01);
  EXPECT_NEAR(back / straight, std::exp(-0.5 * M_PI * M_PI), 0.001);
}

TEST(TurnPrior, AHypothesisSplitsByTheTurnPrior) {
  auto map = splitInternalLanesMap();
  RoadHypotheses set;
  RoadHypothesis h;
  h.lane = map->findLane("in");
  h.weight = 1.0;
  for (AlongEstimate& e : h.model) {
    e.x = AlongVector(301, 10, 0);  // 1 m past the approach's end
    e.P = AlongVector(1, 0.1, 0.01).asDiagonal();
  }
  h.probability[kCruise] = 1.0;
  set.add(h);
  const double sigma = 1.4;
  set.splitAtLaneEnds(*map, 1.0, 0.0, sigma);
  int next[8];
  double prior[8];
  ASSERT_EQ(turnPrior(*map, h.lane, sigma, 8, next, prior), 3);
  ASSERT_EQ(set.size(), 3);
  for (int i = 0; i < set.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (set[i].lane == next[k]) {
        EXPECT_NEAR(set[i].weight, prior[k], 1e-12);
      }
}

TEST(TurnPrior, ADeadEndHasNoSuccessors) {
  auto map = splitInternalLanesMap();
  int next[8];
  double weight[8];
  EXPECT_EQ(turnPrior(*map, map->findLane("east"), 1.0, 8, next, weight), 0);
}

}  // namespace
}  // namespace standoff::tracking
