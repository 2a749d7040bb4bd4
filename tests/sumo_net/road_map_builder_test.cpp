// The trackers' road map built from SUMO networks: a netgenerate'd grid (connections and
// internal lanes), the shipped network, and the nearest-lane lookup on a ~10k-edge grid checked
// against brute force.
#include "sumo_net/road_map_builder.h"

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>
#include <unordered_map>

#include <gtest/gtest.h>

#include "sumo_net/road_network.h"
#include "sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

// netgenerate writes the grid; the test fails (not skips) when it cannot.
RoadNetwork generatedGrid(const test::TempDir& dir, int number, double length) {
  const std::string path = dir.file("grid.net.xml");
  const std::string command = "netgenerate --grid --grid.number=" + std::to_string(number) +
                              " --grid.length=" + std::to_string(length) + " --seed 1 -o " + path +
                              " > " + dir.file("netgenerate.log") + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return loadRoadNetwork(path);
}

TEST(RoadNetworkConnections, GridConnectionsAreReadWithTheirInternalLanes) {
  test::TempDir dir;
  const RoadNetwork net = generatedGrid(dir, 3, 100.0);
  ASSERT_FALSE(net.connections.empty());
  int via = 0, from_internal = 0;
  for (const Connection& c : net.connections) {
    via += c.via.empty() ? 0 : 1;
    from_internal += c.from[0] == ':' ? 1 : 0;
  }
  EXPECT_GT(via, 0);
  EXPECT_GT(from_internal, 0);
  for (const Edge& edge : net.edges)
    if (!edge.internal) {
      EXPECT_FALSE(edge.from_junction.empty()) << edge.id;
      EXPECT_FALSE(edge.to_junction.empty()) << edge.id;
    }
}

TEST(RoadMapBuilder, GridLanesChainThroughInternalLanes) {
  test::TempDir dir;
  const RoadNetwork net = generatedGrid(dir, 3, 100.0);
  const tracking::RoadMap map = buildRoadMap(net);
  int internal = 0;
  for (const tracking::RoadLane& lane : map.lanes()) {
    internal += lane.internal ? 1 : 0;
    // A grid has no dead ends (border junctions have turnarounds): every lane continues, a
    // normal lane into an internal one and an internal one onward.
    EXPECT_FALSE(lane.successors.empty()) << lane.id;
    for (int next : lane.successors)
      if (!lane.internal) {
        EXPECT_TRUE(map.lane(next).internal) << lane.id << " -> " << map.lane(next).id;
      }
    // A successor starts where its lane ends.
    for (int next : lane.successors)
      EXPECT_LT((map.lane(next).points.front() - lane.points.back()).norm(), 0.5)
          << lane.id << " -> " << map.lane(next).id;
    if (!lane.internal) {
      EXPECT_GE(lane.end_junction, 0) << lane.id;
    }
  }
  EXPECT_GT(internal, 0);
  // A straight-on link: A0A1 continues through an internal lane into A1A2.
  const int a0a1 = map.findLane("A0A1_0");
  ASSERT_GE(a0a1, 0);
  bool reaches = false;
  for (int via : map.lane(a0a1).successors)
    for (int next : map.lane(via).successors) reaches = reaches || map.lane(next).id == "A1A2_0";
  EXPECT_TRUE(reaches);
}

TEST(RoadMapBuilder, LinksKeepWhoHasTheRightOfWay) {
  // netgenerate's grid without lights: priority junctions, where the links of the roads that do
  // not have the right of way are minor (state "m"); every SUMO link state maps to one priority.
  test::TempDir dir;
  const RoadNetwork net = generatedGrid(dir, 3, 100.0);
  int minor_states = 0;
  for (const Connection& c : net.connections) minor_states += c.state == 'm' ? 1 : 0;
  ASSERT_GT(minor_states, 0);
  const tracking::RoadMap map = buildRoadMap(net);
  int minor = 0, major = 0;
  for (const tracking::RoadLane& lane : map.lanes()) {
    if (lane.link_priority.empty()) {
      major += static_cast<int>(lane.successors.size());
      continue;
    }
    ASSERT_EQ(lane.link_priority.size(), lane.successors.size()) << lane.id;
    for (std::size_t i = 0; i < lane.successors.size(); ++i)
      (lane.link_priority[i] == tracking::LinkPriority::Minor ? minor : major) += 1;
  }
  EXPECT_GT(minor, 0);
  EXPECT_GT(major, 0);
}

TEST(RoadMapBuilder, ShippedNetworkLoadsWithSignalsAndSuccessors) {
  const RoadNetwork net =
      loadRoadNetwork(std::string(STANDOFF_SOURCE_DIR) + "/sumo_net/default/urban.net.xml.gz");
  const tracking::RoadMap map = buildRoadMap(net);
  EXPECT_GT(map.laneCount(), 500);
  int lights = 0;
  for (const tracking::RoadJunction& j : map.junctions()) lights += j.traffic_light ? 1 : 0;
  EXPECT_GT(lights, 0);
  int continuing = 0, dead_ends = 0;
  for (const tracking::RoadLane& lane : map.lanes()) {
    if (lane.internal) {
      EXPECT_FALSE(lane.successors.empty()) << lane.id;
    }
    (lane.successors.empty() ? dead_ends : continuing) += 1;
  }
  EXPECT_GT(continuing, 20 * dead_ends);
}

TEST(RoadMapBuilder, AnInternalJunctionYieldsOnlyForACarThatEnteredYielding) {
  // netconvert marks every internal junction's link minor ("m"); SUMO's cars brake there only
  // when they entered the junction by a minor link (MSLink::lastWasContMajor). The shipped
  // network has both kinds.
  const RoadNetwork net =
      loadRoadNetwork(std::string(STANDOFF_SOURCE_DIR) + "/sumo_net/default/urban.net.xml.gz");
  const tracking::RoadMap map = buildRoadMap(net);
  std::unordered_map<std::string, char> entry;
  for (const Connection& c : net.connections)
    if (!c.via.empty()) entry.emplace(c.via, c.state);
  int after_major = 0, after_minor = 0;
  for (const Connection& c : net.connections) {
    if (c.from[0] != ':' || c.state != 'm' || !entry.count(c.fromLaneId())) continue;
    const int from = map.findLane(c.fromLaneId());
    const int to = map.findLane(c.via.empty() ? c.toLaneId() : c.via);
    if (from < 0 || to < 0) continue;
    const tracking::RoadLane& lane = map.lane(from);
    const int slot = static_cast<int>(
        std::find(lane.successors.begin(), lane.successors.end(), to) - lane.successors.begin());
    ASSERT_LT(slot, static_cast<int>(lane.successors.size())) << c.fromLaneId();
    const char in = entry[c.fromLaneId()];
    const bool entered_yielding = in == 'm' || in == '=' || in == 's' || in == 'w';
    EXPECT_EQ(tracking::linkPriority(lane, slot),
              entered_yielding ? tracking::LinkPriority::Minor : tracking::LinkPriority::Major)
        << c.fromLaneId() << " entered by '" << in << "'";
    (entered_yielding ? after_minor : after_major) += 1;
  }
  EXPECT_GT(after_major, 0);
  EXPECT_GT(after_minor, 0);
}

TEST(RoadMapBuilder, NearestLaneOnALargeGridMatchesBruteForce) {
  test::TempDir dir;
  const RoadNetwork net = generatedGrid(dir, 70, 100.0);
  ASSERT_GE(net.nonInternalEdgeCount(), 10000);
  const tracking::RoadMap map = buildRoadMap(net);
  std::mt19937_64 rng(11);
  const auto& b = net.boundary_m;
  std::uniform_real_distribution<double> x(b[0] - 50, b[2] + 50), y(b[1] - 50, b[3] + 50);
  for (int q = 0; q < 300; ++q) {
    const Eigen::Vector2d p(x(rng), y(rng));
    double brute = 1e18;
    for (int l = 0; l < map.laneCount(); ++l) brute = std::min(brute, map.project(l, p).distance);
    const tracking::LaneMatch m = map.nearest(p, 30.0);
    if (brute > 30.0) {
      EXPECT_EQ(m.lane, -1);
    } else {
      ASSERT_GE(m.lane, 0);
      EXPECT_NEAR(m.distance, brute, 1e-9);
    }
    tracking::LaneMatch out[8];
    const int n = map.candidates(p, 30.0, out, 8);
    if (n > 0) {
      EXPECT_NEAR(out[0].distance, brute, 1e-9);
    }
  }
}

}  // namespace
}  // namespace standoff::sumo_net
