// Road-aware prediction and the hypothesis set's split / merge / prune, on the synthetic
// junction (approach "in", internal lanes straight / left / right, exits east / north / south).
#include "tracking/road_prediction.h"

#include <limits>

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
  predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, positions);
  // 8 s later the car is on the northern exit, not east of the junction.
  EXPECT_NEAR(positions(0, 16), 12.0, 1e-6);
  EXPECT_GT(positions(1, 16), 12.0);
  // And it slowed for the turn: less than 8 s at 12 m/s.
  EXPECT_LT(positions(1, 16), 12.0 + 8 * 12.0 - 10.0);
}

TEST(RoadPrediction, AFreeDriverSpeedsUpTowardsHisOwnLimitAndNotPastIt) {
  auto map = test::straightMap();  // limit 13.89 m/s
  RoadHypotheses hypotheses;
  hypotheses.add(movingOn(*map, "east", 100, 5));
  RoadPredictionStart start;
  start.lane = map->findLane("east");
  start.s = 100;
  start.v = 5;
  Eigen::Matrix2Xd cruising(2, 41), free(2, 41);
  predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, cruising);
  start.free_flow = 1.0;
  predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, free);
  // A Singer driver keeps his 5 m/s; a free one is at the limit within a few seconds
  // (2.6 m/s^2 from 5 m/s: about 4 s) and stays there.
  EXPECT_NEAR(cruising(0, 40) - 100, 20 * 5.0, 1e-6);
  const double last_speed = (free(0, 40) - free(0, 39)) / 0.5;
  EXPECT_NEAR(last_speed, 13.89, 0.1);
  EXPECT_GT(free(0, 40) - 100, 20 * 13.89 - 25.0);
  EXPECT_LT(free(0, 40) - 100, 20 * 13.89);
  // A slow driver (speed factor 0.8) speeds up to 0.8 x the limit, his own.
  start.speed_factor = 0.8;
  predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, free);
  EXPECT_NEAR((free(0, 40) - free(0, 39)) / 0.5, 0.8 * 13.89, 0.1);
}

// A 300 m approach east ending at x = 0, one link into a 12 m internal lane (limit
// internal_speed) and a road beyond; the link has the given priority.
std::shared_ptr<const RoadMap> approachMap(LinkPriority priority, double internal_speed) {
  std::vector<RoadLane> lanes{test::makeLane("in", {{-300, 0}, {0, 0}}),
                              test::makeLane(":j", {{0, 0}, {12, 0}}, true, internal_speed),
                              test::makeLane("out", {{12, 0}, {800, 0}})};
  lanes[0].successors = {1};
  lanes[0].link_priority = {priority};
  lanes[1].successors = {2};
  return std::make_shared<const RoadMap>(std::move(lanes), std::vector<RoadJunction>{});
}

// The speeds of a prediction (one per period) and where it was slowest.
struct SpeedProfile {
  std::vector<double> v;
  double slowest_mps = 1e9, slowest_x = 0;
};
SpeedProfile profileOf(const Eigen::Matrix2Xd& positions, double Ts) {
  SpeedProfile p;
  for (Eigen::Index k = 1; k < positions.cols(); ++k) {
    const double v = (positions(0, k) - positions(0, k - 1)) / Ts;
    p.v.push_back(v);
    if (v < p.slowest_mps) p.slowest_mps = v, p.slowest_x = positions(0, k);
  }
  return p;
}

Eigen::Matrix2Xd predictApproach(const RoadMap& map, bool junction_approach) {
  RoadHypotheses hypotheses;
  hypotheses.add(movingOn(map, "in", 150, 13.89));
  RoadPredictionStart start;
  start.lane = map.findLane("in");
  start.s = 150;
  start.v = 13.89;
  RoadPredictionOptions options;
  options.junction_approach = junction_approach;
  Eigen::Matrix2Xd positions(2, 41);
  predictAlongRoad(map, hypotheses, nullptr, start, options, positions);
  return positions;
}

TEST(RoadPrediction, AtAMinorLinkTheCarSlowsToWhereItCouldStopAndThenSpeedsUp) {
  auto map = approachMap(LinkPriority::Minor, 13.89);
  const SpeedProfile p = profileOf(predictApproach(*map, true), 0.5);
  // SUMO's rule: down to sqrt(2 b d) = sqrt(2 x 4.5 x 4.5) = 6.36 m/s by 4.5 m before the line
  // (one period's travel of slack), braking no harder than 4.5 m/s^2 ...
  EXPECT_NEAR(p.slowest_mps, 6.36, 0.8);
  EXPECT_NEAR(p.slowest_x, 0.0, 8.0);
  for (std::size_t k = 1; k < p.v.size(); ++k) EXPECT_GT(p.v[k] - p.v[k - 1], -4.5 * 0.5 - 0.3);
  // ... then back at the limit beyond the junction, at the pull-away's 2.6 m/s^2.
  EXPECT_NEAR(p.v.back(), 13.89, 0.05);
  // Without the approach model it never slows.
  EXPECT_GT(profileOf(predictApproach(*map, false), 0.5).slowest_mps, 13.8);
  // With the right of way it does not slow either.
  EXPECT_GT(
      profileOf(predictApproach(*approachMap(LinkPriority::Major, 13.89), true), 0.5).slowest_mps,
      13.8);
}

TEST(RoadPrediction, ATurnIsEnteredAtItsLimitAndAStopSignWithAStop) {
  // A major link into a 6 m/s turn: braked to 6 m/s before the line, not in the turn.
  const SpeedProfile turn =
      profileOf(predictApproach(*approachMap(LinkPriority::Major, 6.0), true), 0.5);
  EXPECT_NEAR(turn.slowest_mps, 6.0, 0.3);
  // It reaches the line at the turn's speed (without the model at full speed), and is back at
  // the limit beyond the junction.
  auto speedAtLine = [](const Eigen::Matrix2Xd& x) {
    for (Eigen::Index k = 1; k < x.cols(); ++k)
      if (x(0, k) >= 0) return (x(0, k) - x(0, k - 1)) / 0.5;
    return -1.0;
  };
  EXPECT_LT(speedAtLine(predictApproach(*approachMap(LinkPriority::Major, 6.0), true)), 6.3);
  EXPECT_GT(speedAtLine(predictApproach(*approachMap(LinkPriority::Major, 6.0), false)), 13.0);
  EXPECT_NEAR(turn.v.back(), 13.89, 0.05);
  // A stop sign: (almost) stopped at the line, then on.
  const SpeedProfile stop =
      profileOf(predictApproach(*approachMap(LinkPriority::Stop, 13.89), true), 0.5);
  EXPECT_NEAR(stop.slowest_mps, 0.0, 1e-9);
  EXPECT_NEAR(stop.slowest_x, 0.0, 1.5);
  EXPECT_GT(stop.v.back(), 10.0);
}

TEST(RoadPrediction, ASlowCarJustBeforeAStopSignHaltsAtItAndGoesOn) {
  // Wherever a slow car chooses its way out just before the line, it halts at the line once and
  // then crosses it (a braking rule that stopped it short would keep it there for good).
  auto map = approachMap(LinkPriority::Stop, 13.89);
  for (double before = 2.0; before <= 6.0; before += 0.1) {
    RoadHypotheses hypotheses;
    hypotheses.add(movingOn(*map, "in", 300 - before, 4.4));
    RoadPredictionStart start;
    start.lane = map->findLane("in");
    start.s = 300 - before;
    start.v = 4.4;
    Eigen::Matrix2Xd positions(2, 21);
    predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, positions);
    const SpeedProfile p = profileOf(positions, 0.5);
    EXPECT_NEAR(p.slowest_mps, 0.0, 1e-9) << before << " m before the line";
    // Halted within 1.5 m before the line.
    EXPECT_GT(p.slowest_x, -1.5) << before << " m before the line";
    EXPECT_LE(p.slowest_x, 1e-6) << before << " m before the line";
    EXPECT_GT(positions(0, 20), 20.0) << before << " m before the line";
  }
}

TEST(RoadPrediction, HeadingPriorPrefersStraightOnAndSumsToOne) {
  auto map = test::junctionMap();
  RoadHypotheses none;
  int next[8];
  double weight[8];
  const int n = successorWeights(*map, none, map->findLane("in"), 1.0, 8, next, weight);
  ASSERT_EQ(n, 3);
  double total = 0, straight = 0, turn = 0;
  for (int i = 0; i < n; ++i) {
    total += weight[i];
    (next[i] == map->findLane(":j_s") ? straight : turn) += weight[i];
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_GT(straight, 0.5);
  // The polyline arcs end a few degrees short of a right angle.
  EXPECT_NEAR(turn / 2 / straight, std::exp(-0.5 * M_PI * M_PI / 4), 0.05);
}

TEST(RoadPrediction, BranchMixtureAveragesTheUnknownTurn) {
  auto map = test::junctionMap();
  RoadHypotheses none;
  RoadPredictionStart start;
  start.lane = map->findLane("in");
  start.s = 560;
  start.v = 10;
  RoadPredictionOptions mixture, straight;
  straight.branch_mixture = false;
  Eigen::Matrix2Xd mixed(2, 17), single(2, 17);
  predictAlongRoad(*map, none, nullptr, start, mixture, mixed);
  predictAlongRoad(*map, none, nullptr, start, straight, single);
  EXPECT_NEAR(single(1, 16), 0.0, 1e-9);          // straight on, east
  EXPECT_NEAR(single(0, 16), 40.0, 1e-6);         // 80 m on: 40 to the stop line, 12 across, 28 on
  EXPECT_NEAR(mixed(1, 16), 0.0, 1e-6);           // left and right cancel
  EXPECT_LT(mixed(0, 16), single(0, 16) - 10.0);  // the turns pull it back west
  // Before the junction both agree.
  EXPECT_TRUE(mixed.col(2).isApprox(single.col(2), 1e-12));
}

// A car 2 m into the junction at 6 m/s, held on the left turn (with weight left_weight) and on
// straight on: the hypotheses and one prediction start on each of the two lanes.
struct TwoWays {
  std::shared_ptr<const RoadMap> map = test::junctionMap();
  RoadHypotheses hypotheses;
  RoadPredictionStart starts[2];

  explicit TwoWays(double left_weight) {
    hypotheses.add(movingOn(*map, ":j_l", 2, 6, left_weight));
    hypotheses.add(movingOn(*map, ":j_s", 2, 6, 1.0 - left_weight));
    starts[0].lane = map->findLane(":j_l");
    starts[1].lane = map->findLane(":j_s");
    for (RoadPredictionStart& start : starts) start.s = 2, start.v = 6;
  }
};

TEST(RoadPrediction, StartsOnSeveralLanesMixByTheirWeights) {
  // The car is on the left turn or straight on (3 : 1): the prediction is the weighted mean of
  // the predictions from each lane, whose branches are carried on independently.
  TwoWays ways(0.75);
  auto& [map, hypotheses, starts] = ways;
  starts[0].weight = 3;
  starts[1].weight = 1;
  starts[1].free_flow = 1.0;  // each start keeps its own models
  Eigen::Matrix2Xd left(2, 17), straight(2, 17), mixed(2, 17);
  const RoadPredictionOptions options;
  predictAlongRoad(*map, hypotheses, nullptr, starts[0], options, left);
  predictAlongRoad(*map, hypotheses, nullptr, starts[1], options, straight);
  predictAlongRoad(*map, hypotheses, nullptr, starts, 2, options, mixed);
  EXPECT_TRUE(mixed.isApprox(0.75 * left + 0.25 * straight, 1e-12));
  EXPECT_GT((left.col(16) - straight.col(16)).norm(), 30.0);  // the two ways really part
}

TEST(RoadPrediction, StartsWhoseWeightsSayNothingCountAlike) {
  TwoWays ways(0.5);
  auto& [map, hypotheses, starts] = ways;
  Eigen::Matrix2Xd alike(2, 17), zero(2, 17), infinite(2, 17);
  const RoadPredictionOptions options;
  predictAlongRoad(*map, hypotheses, nullptr, starts, 2, options, alike);
  for (RoadPredictionStart& start : starts) start.weight = 0;
  predictAlongRoad(*map, hypotheses, nullptr, starts, 2, options, zero);
  starts[0].weight = starts[1].weight = std::numeric_limits<double>::infinity();
  predictAlongRoad(*map, hypotheses, nullptr, starts, 2, options, infinite);
  EXPECT_TRUE(zero.allFinite());
  EXPECT_TRUE(zero.isApprox(alike, 1e-12));
  EXPECT_TRUE(infinite.isApprox(alike, 1e-12));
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
  predictAlongRoad(*map, hypotheses, nullptr, start, RoadPredictionOptions{}, positions);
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

TEST(RoadHypothesesSet, BranchesPutBeforeTheirStartFoldBackOntoTheApproachAndSplitAgain) {
  // A car predicted over the line (while no look saw it) that the returns put back in the
  // queue 30 m before it: its branch hypotheses return to the approach, as one, and split into
  // every branch again at the line.
  auto map = test::junctionMap();
  RoadHypotheses set;
  RoadHypothesis straight = movingOn(*map, ":j_s", -30, 0.5, 0.7);
  RoadHypothesis left = movingOn(*map, ":j_l", -30, 0.5, 0.3);
  set.add(straight);
  set.add(left);
  set.add(movingOn(*map, "east", 50, 10, 0.01));  // well on its lane: stays
  set.foldBackBeforeLaneStarts(*map, 15.0, 1.0);
  ASSERT_EQ(set.size(), 2);
  const int in = map->findLane("in");
  int on_approach = -1;
  for (int i = 0; i < set.size(); ++i)
    if (set[i].lane == in) on_approach = i;
  ASSERT_GE(on_approach, 0);
  EXPECT_NEAR(set[on_approach].combined().x(0), 600 - 30, 1e-9);
  EXPECT_NEAR(set[on_approach].weight, 1.0, 1e-12);  // the twins merged, weights added
  // A few metres before the start is the filter's noise: no fold.
  RoadHypotheses near;
  near.add(movingOn(*map, ":j_l", -5, 8, 1.0));
  near.foldBackBeforeLaneStarts(*map, 15.0, 1.0);
  ASSERT_EQ(near.size(), 1);
  EXPECT_EQ(near[0].lane, map->findLane(":j_l"));
}

}  // namespace
}  // namespace standoff::tracking
