// runRoadMap on the bundled network: the road tracker's map carries the fastest routes' turn
// shares by tracking.route_turns, and none with 0 (the heading prior alone).
#include "cosim/run_road_map.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sumo_net/road_network.h"
#include "tracking/turn_prior.h"

namespace standoff::cosim {
namespace {

ResolvedInputs bundledInputs() {
  ResolvedInputs in;
  in.net_path = std::string(STANDOFF_SOURCE_DIR) + "/sumo_net/default/urban.net.xml.gz";
  in.network = sumo_net::loadRoadNetwork(in.net_path);
  return in;
}

TEST(RunRoadMap, LanesCarryTheFastestRoutesTurnShares) {
  const ResolvedInputs in = bundledInputs();
  Scenario s;
  ASSERT_GT(s.tracker.route_turns, 0);  // the default
  const auto map = runRoadMap(s, in);
  ASSERT_NE(map, nullptr);
  int branching = 0, differs = 0;
  for (int i = 0; i < map->laneCount(); ++i) {
    const tracking::RoadLane& lane = map->lane(i);
    if (lane.internal) {
      EXPECT_TRUE(lane.turn_share.empty()) << lane.id;
      continue;
    }
    EXPECT_GE(lane.road, 0) << lane.id;
    if (lane.successors.size() < 2) continue;
    ++branching;
    ASSERT_EQ(lane.turn_share.size(), lane.successors.size()) << lane.id;
    double total = 0;
    for (double share : lane.turn_share) total += share;
    EXPECT_NEAR(total, 1.0, 1e-9) << lane.id;
    // Where the routes' favourite is not the straightest branch, the prior follows the routes.
    int next[tracking::kMaxTurnSuccessors];
    double heading[tracking::kMaxTurnSuccessors];
    const int n = tracking::headingTurnPrior(*map, i, tracking::kDefaultTurnSigmaRad,
                                             tracking::kMaxTurnSuccessors, next, heading);
    for (int k = 0; k < n; ++k) differs += std::abs(lane.turn_share[k] - heading[k]) > 0.05;
  }
  EXPECT_GT(branching, 100);
  EXPECT_GT(differs, branching / 4);
}

TEST(RunRoadMap, ZeroRouteWeightLeavesTheHeadingPriorAndSingerHasNoMap) {
  const ResolvedInputs in = bundledInputs();
  Scenario s;
  s.tracker.route_turns = 0;
  const auto map = runRoadMap(s, in);
  ASSERT_NE(map, nullptr);
  for (const tracking::RoadLane& lane : map->lanes()) EXPECT_TRUE(lane.turn_share.empty());
  s.tracker.model = TrackerModel::Singer;
  EXPECT_EQ(runRoadMap(s, in), nullptr);
}

TEST(RunRoadMap, LanesOfOneEdgeShareTheirRoad) {
  const ResolvedInputs in = bundledInputs();
  Scenario s;
  const auto map = runRoadMap(s, in);
  // SUMO names a lane edge_index: the lanes of one edge have one road, different edges others.
  auto edgeOf = [](const std::string& id) { return id.substr(0, id.rfind('_')); };
  for (int i = 0; i + 1 < map->laneCount(); ++i) {
    const tracking::RoadLane& a = map->lane(i);
    const tracking::RoadLane& b = map->lane(i + 1);
    if (a.internal || b.internal) continue;
    EXPECT_EQ(edgeOf(a.id) == edgeOf(b.id), a.road == b.road) << a.id << " " << b.id;
  }
}

}  // namespace
}  // namespace standoff::cosim
