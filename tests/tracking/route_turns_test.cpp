// Turn shares from the fastest routes, on networks small enough to count every route by hand.
#include "tracking/route_turns.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracking/road_hypotheses.h"
#include "tracking/road_hypothesis.h"
#include "tracking/road_prediction.h"
#include "tracking/road_scenarios.h"

namespace standoff::tracking {
namespace {

using test::makeLane;

// A copy of map with the route turn shares added (the tests keep the plain map to compare).
RoadMap withShares(const RoadMap& map, const RouteTurnOptions& options) {
  RoadMap copy = map;
  addRouteTurnShares(copy, options);
  return copy;
}

// A corridor "a" -> "b" -> "c" along x, and at the end of "a" a right turn into the dead-end
// spur "d". From a the fastest routes go to b, c (both through b) and d: 2 of 3 go straight on.
std::shared_ptr<const RoadMap> corridorWithSpur() {
  return test::buildMap({makeLane("a", {{0, 0}, {200, 0}}),              // 0
                         makeLane(":a_s", {{200, 0}, {210, 0}}, true),   // 1
                         makeLane(":a_r", {{200, 0}, {205, -5}}, true),  // 2
                         makeLane("b", {{210, 0}, {410, 0}}),            // 3
                         makeLane("d", {{205, -5}, {205, -205}}),        // 4
                         makeLane(":b_s", {{410, 0}, {420, 0}}, true),   // 5
                         makeLane("c", {{420, 0}, {620, 0}})},           // 6
                        {{0, 1}, {0, 2}, {1, 3}, {2, 4}, {3, 5}, {5, 6}});
}

// From "s" two ways to "t": over "l" (left) or "r" (right), l_extra metres longer on the left.
std::shared_ptr<const RoadMap> diamond(double l_extra) {
  return test::buildMap({makeLane("s", {{0, 0}, {100, 0}}),                                 // 0
                         makeLane(":s_l", {{100, 0}, {105, 5}}, true),                      // 1
                         makeLane(":s_r", {{100, 0}, {105, -5}}, true),                     // 2
                         makeLane("l", {{105, 5}, {205 + l_extra, 5}}),                     // 3
                         makeLane("r", {{105, -5}, {205, -5}}),                             // 4
                         makeLane(":l_t", {{205 + l_extra, 5}, {210 + l_extra, 0}}, true),  // 5
                         makeLane(":r_t", {{205, -5}, {210 + l_extra, 0}}, true),           // 6
                         makeLane("t", {{210 + l_extra, 0}, {400, 0}})},                    // 7
                        {{0, 1}, {0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 6}, {5, 7}, {6, 7}});
}

TEST(RouteTurns, CountsTheFastestRoutesThroughEachBranchPerOrigin) {
  auto map = corridorWithSpur();
  const auto flows = routeFlows(*map, RouteTurnOptions{});
  // Four roads, every one an origin: from a, 2 routes via b and 1 into d; nothing else reaches
  // a's end. Per origin: 2 / 4 and 1 / 4.
  ASSERT_EQ(flows.lane[0].size(), 2u);
  EXPECT_NEAR(flows.lane[0][0], 0.5, 1e-12);
  EXPECT_NEAR(flows.lane[0][1], 0.25, 1e-12);
  // b: the one route a -> c and the one b -> c: 2 / 4.
  ASSERT_EQ(flows.lane[3].size(), 1u);
  EXPECT_NEAR(flows.lane[3][0], 0.5, 1e-12);
  EXPECT_TRUE(flows.lane[1].empty());  // internal lanes carry no flow of their own
  EXPECT_TRUE(flows.lane[6].empty());  // a dead end has no successor
}

TEST(RouteTurns, EquallyFastRoutesShareTheirCount) {
  auto tie = routeFlows(*diamond(0.0), RouteTurnOptions{});
  // From s: l and r one route each, t by both halves; 1.5 each way, over 4 origins.
  EXPECT_NEAR(tie.lane[0][0], 1.5 / 4, 1e-12);
  EXPECT_NEAR(tie.lane[0][1], 1.5 / 4, 1e-12);
  // One metre longer on the left: t goes right only.
  auto longer = routeFlows(*diamond(1.0), RouteTurnOptions{});
  EXPECT_NEAR(longer.lane[0][0], 1.0 / 4, 1e-12);
  EXPECT_NEAR(longer.lane[0][1], 2.0 / 4, 1e-12);
}

TEST(RouteTurns, SharesBlendTheRoutesWithTheHeadingPriorByHowManyRoutesPass) {
  auto map = corridorWithSpur();
  RouteTurnOptions options;
  options.route_weight = 0.8;
  options.pseudo_flow = 1.0;
  const RoadMap shared = withShares(*map, options);
  int next[8];
  double heading[8];
  ASSERT_EQ(headingTurnPrior(*map, 0, options.heading_sigma_rad, 8, next, heading), 2);
  // F = 0.75 routes per origin leave a: trust = 0.8 * 0.75 / 1.75.
  const double trust = 0.8 * 0.75 / 1.75;
  const std::vector<double>& share = shared.lane(0).turn_share;
  ASSERT_EQ(share.size(), 2u);
  EXPECT_NEAR(share[0], trust * 2.0 / 3.0 + (1 - trust) * heading[0], 1e-12);
  EXPECT_NEAR(share[1], trust * 1.0 / 3.0 + (1 - trust) * heading[1], 1e-12);
  EXPECT_NEAR(share[0] + share[1], 1.0, 1e-12);
  // The turn prior now reads the shares, in the filter's split and in the prediction.
  double weight[8];
  ASSERT_EQ(turnPrior(shared, 0, options.heading_sigma_rad, 8, next, weight), 2);
  EXPECT_NEAR(weight[0], share[0], 1e-12);
  EXPECT_NEAR(weight[1], share[1], 1e-12);
  // Nothing else about the map changes.
  EXPECT_EQ(shared.laneCount(), map->laneCount());
  EXPECT_DOUBLE_EQ(shared.lane(4).length_m, map->lane(4).length_m);
  EXPECT_TRUE(shared.lane(1).turn_share.empty());
}

TEST(RouteTurns, AZeroWeightLeavesTheHeadingPriorAlone) {
  auto map = corridorWithSpur();
  RouteTurnOptions options;
  options.route_weight = 0;
  const RoadMap same = withShares(*map, options);
  for (const RoadLane& lane : same.lanes()) EXPECT_TRUE(lane.turn_share.empty()) << lane.id;
}

TEST(RouteTurns, LanesOfOneRoadPoolTheirRoutes) {
  // Two side-by-side lanes of road 7 into the junction of corridorWithSpur's a; the left one goes
  // straight only, the right one straight or right. Straight-on routes count once for the road.
  std::vector<RoadLane> lanes = {makeLane("a_0", {{0, 0}, {200, 0}}),             // 0
                                 makeLane("a_1", {{0, 3.2}, {200, 3.2}}),         // 1
                                 makeLane(":a_s", {{200, 3.2}, {210, 0}}, true),  // 2
                                 makeLane(":a_r", {{200, 0}, {205, -5}}, true),   // 3
                                 makeLane("b", {{210, 0}, {410, 0}}),             // 4
                                 makeLane("d", {{205, -5}, {205, -205}})};        // 5
  lanes[0].road = lanes[1].road = 7;
  auto map = test::buildMap(std::move(lanes), {{0, 3}, {1, 2}, {2, 4}, {3, 5}});
  const auto flows = routeFlows(*map, RouteTurnOptions{});
  // Three roads (a, b, d): from a one route each to b and d.
  EXPECT_NEAR(flows.lane[0][0], 1.0 / 3, 1e-12);
  EXPECT_NEAR(flows.lane[1][0], 1.0 / 3, 1e-12);
}

TEST(RouteTurns, ABigNetworkCountsFromASampleOfOrigins) {
  // A 30 x 30 grid of one-way roads east and north: 1800 roads, more than the budget allows.
  std::vector<RoadLane> lanes;
  const int n = 30;
  const double step = 100;
  auto id = [](const char* kind, int i, int j) {
    return std::string(kind) + std::to_string(i) + "_" + std::to_string(j);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      lanes.push_back(
          makeLane(id("e", i, j), {{i * step + 5, j * step}, {(i + 1) * step - 5, j * step}}));
      lanes.push_back(
          makeLane(id("n", i, j), {{i * step, j * step + 5}, {i * step, (j + 1) * step - 5}}));
    }
  // The east road (i, j) ends at node (i+1, j): on to east (i+1, j) or north (i+1, j); the
  // north road (i, j) ends at node (i, j+1): on to north (i, j+1) or east (i, j+1).
  std::vector<std::pair<int, int>> links;
  auto east = [&](int i, int j) { return 2 * (i * n + j); };
  auto north = [&](int i, int j) { return 2 * (i * n + j) + 1; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n) {
        const Eigen::Vector2d at((i + 1) * step, j * step);
        lanes.push_back(makeLane(id(":es", i, j),
                                 {at + Eigen::Vector2d(-5, 0), at + Eigen::Vector2d(5, 0)}, true));
        links.push_back({east(i, j), static_cast<int>(lanes.size()) - 1});
        links.push_back({static_cast<int>(lanes.size()) - 1, east(i + 1, j)});
        lanes.push_back(makeLane(id(":en", i, j),
                                 {at + Eigen::Vector2d(-5, 0), at + Eigen::Vector2d(0, 5)}, true));
        links.push_back({east(i, j), static_cast<int>(lanes.size()) - 1});
        links.push_back({static_cast<int>(lanes.size()) - 1, north(i + 1, j)});
      }
      if (j + 1 < n) {
        const Eigen::Vector2d at(i * step, (j + 1) * step);
        lanes.push_back(makeLane(id(":nn", i, j),
                                 {at + Eigen::Vector2d(0, -5), at + Eigen::Vector2d(0, 5)}, true));
        links.push_back({north(i, j), static_cast<int>(lanes.size()) - 1});
        links.push_back({static_cast<int>(lanes.size()) - 1, north(i, j + 1)});
        lanes.push_back(makeLane(id(":ne", i, j),
                                 {at + Eigen::Vector2d(0, -5), at + Eigen::Vector2d(5, 0)}, true));
        links.push_back({north(i, j), static_cast<int>(lanes.size()) - 1});
        links.push_back({static_cast<int>(lanes.size()) - 1, east(i, j + 1)});
      }
    }
  auto map = test::buildMap(std::move(lanes), links);
  RouteTurnOptions options;
  options.work_budget = 1e6;  // 1800 roads: 555 origins
  const RoadMap shared = withShares(*map, options);
  // Every east road with both branches has shares that sum to one, and near the grid's north
  // edge (few roads above) the routes keep going east more than the symmetric heading prior says.
  const RoadLane& high = shared.lane(east(5, n - 2));
  ASSERT_EQ(high.turn_share.size(), 2u);
  EXPECT_NEAR(high.turn_share[0] + high.turn_share[1], 1.0, 1e-12);
  EXPECT_GT(high.turn_share[0], high.turn_share[1]);
  // The sample's shares are near those from every origin on a road many routes use.
  options.work_budget = 1e9;
  const RoadMap exact = withShares(*map, options);
  for (const auto& [i, j] : {std::pair{10, 10}, std::pair{5, 20}, std::pair{20, 5}}) {
    const RoadLane& sampled = shared.lane(east(i, j));
    const RoadLane& every = exact.lane(east(i, j));
    ASSERT_EQ(every.turn_share.size(), 2u);
    EXPECT_NEAR(sampled.turn_share[0], every.turn_share[0], 0.05) << i << ", " << j;
  }
}

// Road m is entered from w and from s and leaves by e (straight on) or n (left). From s a
// shortcut x reaches n faster than through m, so of the routes that came from s none turns left
// at m's end; of those from w half do.
std::shared_ptr<const RoadMap> twoWaysIn() {
  std::vector<RoadLane> lanes = {makeLane("w", {{-200, 0}, {0, 0}}),             // 0
                                 makeLane(":w_m", {{0, 0}, {10, 0}}, true),      // 1
                                 makeLane("m", {{10, 0}, {200, 0}}),             // 2
                                 makeLane("s", {{5, -200}, {5, -5}}),            // 3
                                 makeLane(":s_m", {{5, -5}, {10, 0}}, true),     // 4
                                 makeLane(":m_e", {{200, 0}, {210, 0}}, true),   // 5
                                 makeLane("e", {{210, 0}, {400, 0}}),            // 6
                                 makeLane(":m_n", {{200, 0}, {205, 5}}, true),   // 7
                                 makeLane("n", {{205, 5}, {205, 400}}),          // 8
                                 makeLane(":s_x", {{5, -5}, {6, -5}}, true),     // 9
                                 makeLane("x", {{6, -5}, {204, 4}}),             // 10
                                 makeLane(":x_n", {{204, 4}, {205, 5}}, true)};  // 11
  const int roads[] = {0, -1, 1, 2, -1, -1, 3, -1, 4, -1, 5, -1};
  for (std::size_t i = 0; i < lanes.size(); ++i) lanes[i].road = roads[i];
  return test::buildMap(std::move(lanes), {{0, 1},
                                           {1, 2},
                                           {3, 4},
                                           {4, 2},
                                           {2, 5},
                                           {5, 6},
                                           {2, 7},
                                           {7, 8},
                                           {3, 9},
                                           {9, 10},
                                           {10, 11},
                                           {11, 8}});
}

TEST(RouteTurns, CountsTheRoutesByTheRoadTheyCameFrom) {
  const RouteFlows flows = routeFlows(*twoWaysIn(), RouteTurnOptions{});
  // Six origins. Leaving m: from w one route each way, from s only the one to e, and from m
  // itself one each way (those came from nowhere).
  ASSERT_EQ(flows.lane[2].size(), 2u);
  EXPECT_NEAR(flows.lane[2][0], 3.0 / 6, 1e-12);
  EXPECT_NEAR(flows.lane[2][1], 2.0 / 6, 1e-12);
  ASSERT_EQ(flows.lane_from[2].size(), 2u);
  for (const RouteFlows::From& from : flows.lane_from[2]) {
    ASSERT_EQ(from.flow.size(), 2u);
    EXPECT_NEAR(from.flow[0], 1.0 / 6, 1e-12) << from.road;
    EXPECT_NEAR(from.flow[1], from.road == 0 ? 1.0 / 6 : 0.0, 1e-12) << from.road;
  }
}

TEST(RouteTurns, AHypothesisTurnsByTheRoadItCameFrom) {
  auto plain = twoWaysIn();
  RouteTurnOptions options;
  const RoadMap map = withShares(*plain, options);
  ASSERT_EQ(map.lane(2).turn_share_from.size(), 2u);
  // A car 2 m into m (12 m past w's end) remembers that it came from w.
  RoadHypotheses set;
  RoadHypothesis h;
  h.lane = 0;
  h.weight = 1.0;
  for (AlongEstimate& e : h.model) {
    e.x = AlongVector(212, 10, 0);
    e.P = AlongVector(1, 0.1, 0.01).asDiagonal();
  }
  h.probability[kCruise] = 1.0;
  set.add(h);
  set.splitAtLaneEnds(map, 1.0);
  ASSERT_EQ(set.size(), 1);
  EXPECT_EQ(set[0].lane, 2);
  EXPECT_EQ(set[0].from_road, 0);
  // At m's end it splits by the shares of the cars from w; one from s would go straight on more.
  auto leftShare = [&](int from_road) {
    RoadHypotheses at_end;
    RoadHypothesis c = set[0];
    c.from_road = from_road;
    for (AlongEstimate& e : c.model) e.x(0) = map.lane(2).length_m + 1;
    at_end.add(c);
    at_end.splitAtLaneEnds(map, 1.0);
    double left = 0;
    for (int i = 0; i < at_end.size(); ++i)
      if (at_end[i].lane == 7) left += at_end[i].weight;
    return left;
  };
  int next[8];
  double from_w[8], from_s[8], any[8];
  turnPrior(map, 2, options.heading_sigma_rad, 8, next, from_w, 0);
  turnPrior(map, 2, options.heading_sigma_rad, 8, next, from_s, 2);
  turnPrior(map, 2, options.heading_sigma_rad, 8, next, any, 77);  // a road no route came from
  EXPECT_NEAR(leftShare(0), from_w[1], 1e-12);
  EXPECT_NEAR(leftShare(2), from_s[1], 1e-12);
  EXPECT_LT(from_s[1], from_w[1]);
  EXPECT_NEAR(any[1], map.lane(2).turn_share[1], 1e-12);
  // Without the history the lanes carry the shares of all routes only.
  options.by_previous_road = false;
  EXPECT_TRUE(withShares(*plain, options).lane(2).turn_share_from.empty());
}

TEST(RouteTurns, ThePredictionBranchesByTheRoadTheCarCameFrom) {
  const RoadMap map = withShares(*twoWaysIn(), RouteTurnOptions{});
  // 10 s before m's end at 10 m/s; 20 s ahead the branches are well past the junction.
  RoadPredictionStart start;
  start.lane = 2;
  start.s = map.lane(2).length_m - 100;
  start.v = 10;
  Eigen::Matrix2Xd from_w(2, 41), from_s(2, 41);
  const RoadHypotheses none;
  start.from_road = 0;
  predictAlongRoad(map, none, nullptr, start, RoadPredictionOptions{}, from_w);
  start.from_road = 2;
  predictAlongRoad(map, none, nullptr, start, RoadPredictionOptions{}, from_s);
  // The north branch weighs less for a car from s: the mean lies further east and less north.
  EXPECT_GT(from_s(0, 40), from_w(0, 40) + 1);
  EXPECT_LT(from_s(1, 40), from_w(1, 40) - 1);
  // Before the junction both are the same.
  EXPECT_NEAR((from_s.col(10) - from_w.col(10)).norm(), 0.0, 1e-9);
}

TEST(RouteTurns, InvalidOptionsAreRefusedByName) {
  auto map = corridorWithSpur();
  RouteTurnOptions bad;
  bad.route_weight = 1.5;
  EXPECT_THROW(withShares(*map, bad), std::invalid_argument);
  bad = RouteTurnOptions{};
  bad.pseudo_flow = 0;
  EXPECT_NE(bad.validate().find("pseudo_flow"), std::string::npos);
}

TEST(RoadMapTurnShares, AreCheckedWhenTheMapIsBuilt) {
  auto lanes = corridorWithSpur()->lanes();
  auto with = [&](std::vector<double> share) {
    auto copy = lanes;
    copy[0].turn_share = std::move(share);
    return RoadMap(std::move(copy), {});
  };
  EXPECT_NO_THROW(with({0.7, 0.3}));
  EXPECT_THROW(with({1.0}), std::invalid_argument);        // one per successor
  EXPECT_THROW(with({1.2, -0.2}), std::invalid_argument);  // >= 0
  EXPECT_THROW(with({0.5, 0.4}), std::invalid_argument);   // sum 1
  // Set on a built map, the shares are checked the same way.
  RoadMap map(lanes, {});
  EXPECT_NO_THROW(map.setTurnShares(0, {0.7, 0.3}, {{4, {0.5, 0.5}}}));
  EXPECT_THROW(map.setTurnShares(0, {1.0}, {}), std::invalid_argument);
  EXPECT_THROW(map.setTurnShares(0, {0.7, 0.3}, {{-1, {0.5, 0.5}}}), std::invalid_argument);
  EXPECT_THROW(map.setTurnShares(0, {0.7, 0.3}, {{4, {0.5, 0.4}}}), std::invalid_argument);
  EXPECT_EQ(map.lane(0).turn_share_from.size(), 1u);  // a refused set changes nothing
}

}  // namespace
}  // namespace standoff::tracking
