// The road prediction at a known traffic light, on the synthetic junction (approach "in" from
// x = -600 to the stop line at x = 0, then straight / left / right): a car waits at red, passes
// at green, passes a yellow it can no longer stop for, and a stopped car pulls away once the
// queue in front of it moves.
#include <gtest/gtest.h>

#include "tracking/road_prediction.h"
#include "tracking/road_scenarios.h"
#include "tracking/road_signals.h"

namespace standoff::tracking {
namespace {

constexpr int kCols = 25;  // 12 s at Ts = 0.5

struct LitJunction {
  std::shared_ptr<const RoadMap> map = test::junctionMap();
  RoadSignals signals{map->laneCount()};
  RoadHypotheses none;
  RoadPredictionOptions options;

  // Every move out of "in" shows `phases` (one character: all three links alike).
  LitJunction(std::vector<SignalPhase> phases, int phase, double remaining_s) {
    for (SignalPhase& p : phases) p.state = std::string(3, p.state[0]);
    const int program = signals.addProgram({"j", std::move(phases), phase, remaining_s});
    const int in = map->findLane("in");
    for (int i = 0; i < 3; ++i) signals.control(*map, in, map->lane(in).successors[i], program, i);
    options.branch_mixture = false;  // straight on: positions on the x axis
  }

  Eigen::Matrix2Xd predict(const RoadPredictionStart& start, bool with_signals = true) const {
    Eigen::Matrix2Xd positions(2, kCols);
    predictAlongRoad(*map, none, with_signals ? &signals : nullptr, start, options, positions);
    return positions;
  }

  RoadPredictionStart on(const std::string& lane, double s, double v, bool stopped = false) const {
    RoadPredictionStart start;
    start.lane = map->findLane(lane);
    start.s = s;
    start.v = v;
    start.stopped = stopped;
    return start;
  }
};

TEST(RoadPredictionAtLights, ACarReachingARedLineWaitsThereAndLeavesAtGreen) {
  // Red for the next 10 s, then green.
  LitJunction j({{10, "r"}, {30, "G"}}, 0, 10);
  const Eigen::Matrix2Xd lit = j.predict(j.on("in", 550, 12.5));
  // 50 m to the line at 12.5 m/s: there after 4 s, and still there at 9.5 s.
  EXPECT_NEAR(lit(0, 8), 0.0, 1e-9);
  EXPECT_NEAR(lit(0, 19), 0.0, 1e-9);
  // Green at 10 s: at 12 s it has pulled away at 2.6 m/s^2 (5 to 10 m, in whole periods).
  EXPECT_GT(lit(0, 24), 5.0);
  EXPECT_LT(lit(0, 24), 10.0);
  // Without the light it would have driven on.
  EXPECT_NEAR(j.predict(j.on("in", 550, 12.5), false)(0, 20), 75.0, 1e-6);
}

TEST(RoadPredictionAtLights, AGreenLineIsPassed) {
  LitJunction j({{10, "r"}, {30, "G"}}, 1, 30);
  EXPECT_TRUE(j.predict(j.on("in", 550, 12.5)).isApprox(j.predict(j.on("in", 550, 12.5), false)));
}

TEST(RoadPredictionAtLights, AYellowTooLateToStopForIsPassedAnEarlyOneIsNot) {
  // Yellow from t = 0 for 3 s, then red for 30 s. At 12 m/s a car needs 16 m (b = 4.5 m/s^2)
  // to stop: 6 m before the line it passes, 30 m before it stops.
  LitJunction j({{3, "y"}, {30, "r"}, {30, "G"}}, 0, 3);
  EXPECT_GT(j.predict(j.on("in", 594, 12))(0, 8), 30.0);
  EXPECT_NEAR(j.predict(j.on("in", 570, 12))(0, 8), 0.0, 1e-9);
}

TEST(RoadPredictionAtLights, AStoppedCarMovesWhenTheQueueInFrontOfItHas) {
  // Green from t = 2 s; the car waits 30 m behind the line: the start wave (5 m/s) reaches it
  // 6 s after green, at t = 8 s.
  LitJunction j({{2, "r"}, {30, "G"}}, 0, 2);
  const Eigen::Matrix2Xd p = j.predict(j.on("in", 570, 0.1, true));
  EXPECT_NEAR(p(0, 15), -30.0, 1e-9);
  EXPECT_GT(p(0, 24), -30.0 + 15.0);  // 4 s at 2.6 m/s^2: about 21 m
  // At a light that stays red it stays; with no light known it stays too.
  LitJunction red({{60, "r"}, {30, "G"}}, 0, 60);
  EXPECT_NEAR(red.predict(red.on("in", 570, 0.1, true))(0, 24), -30.0, 1e-9);
  EXPECT_NEAR(j.predict(j.on("in", 570, 0.1, true), false)(0, 24), -30.0, 1e-9);
}

TEST(RoadPredictionAtLights, ACrawlingCarInFrontOfARedLightIsTakenAsQueued) {
  // 1 m/s, not flagged stopped: the filter lags a queue's stop and start.
  LitJunction j({{20, "r"}, {30, "G"}}, 0, 20);
  EXPECT_NEAR(j.predict(j.on("in", 570, 1.0))(0, 24), -30.0, 1e-9);
  // Without the light it creeps on.
  EXPECT_GT(j.predict(j.on("in", 570, 1.0), false)(0, 24), -30.0 + 5.0);
}

TEST(RoadPredictionAtLights, AStoppedHypothesisCarriedIntoTheJunctionWaitsAtItsLine) {
  // The filter carried the stopped car 2 m over the line onto the straight internal lane.
  LitJunction j({{20, "r"}, {30, "G"}}, 0, 20);
  const Eigen::Matrix2Xd p = j.predict(j.on(":j_s", 2, 0.0, true));
  EXPECT_NEAR(p(0, 24), 0.0, 1e-9);  // back at the line, waiting
}

TEST(RoadPredictionAtLights, AStoppedCarPullsAwayUpToItsOwnSpeedFactorTimesTheLimit) {
  // Green at once, the car at the line: it pulls away at 2.6 m/s^2 up to its own limit, 0.7 x
  // the approach's (a slow driver) instead of up to the limit.
  LitJunction j({{30, "G"}}, 0, 30);
  RoadPredictionStart start = j.on("in", 600, 0.0, true);
  start.speed_factor = 0.7;
  const double own_limit = 0.7 * j.map->lane(j.map->findLane(":j_s")).speed_limit_mps;
  const Eigen::Matrix2Xd p = j.predict(start);
  EXPECT_NEAR((p(0, 24) - p(0, 23)) / 0.5, own_limit, 1e-6);
}

}  // namespace
}  // namespace standoff::tracking
