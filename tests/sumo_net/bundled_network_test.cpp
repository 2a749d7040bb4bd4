// The committed default network (sumo_net/default/urban.net.xml.gz) has what the scenarios need:
// city size, signals, a street hierarchy of 30-50 km/h with one- and two-lane roads.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "sumo_net/road_network.h"

namespace standoff::sumo_net {
namespace {

const RoadNetwork& bundled() {
  static const RoadNetwork net =
      loadRoadNetwork(std::string(STANDOFF_SOURCE_DIR) + "/sumo_net/default/urban.net.xml.gz");
  return net;
}

TEST(BundledNetwork, CoversAboutThreeByThreeKilometres) {
  const auto& b = bundled().boundary_m;
  EXPECT_NEAR(b[2] - b[0], 3000.0, 300.0);
  EXPECT_NEAR(b[3] - b[1], 3000.0, 300.0);
}

TEST(BundledNetwork, HasTrafficLights) {
  int lights = 0;
  for (const Junction& junction : bundled().junctions) lights += junction.type == "traffic_light";
  EXPECT_GE(lights, 1);
}

TEST(BundledNetwork, HasManyPassengerEdges) { EXPECT_GE(bundled().passengerEdges().size(), 100u); }

TEST(BundledNetwork, SpeedsAreUrbanBetween30And50KmH) {
  std::set<double> speeds;
  for (const Edge* edge : bundled().passengerEdges()) {
    EXPECT_GE(edge->speed_mps, 8.0) << edge->id;
    EXPECT_LE(edge->speed_mps, 14.0) << edge->id;
    speeds.insert(edge->speed_mps);
  }
  EXPECT_GE(speeds.size(), 2u) << "expected a mix of street speeds";
}

TEST(BundledNetwork, HasOneAndTwoLaneEdges) {
  std::set<size_t> lane_counts;
  for (const Edge* edge : bundled().passengerEdges()) lane_counts.insert(edge->lanes.size());
  EXPECT_TRUE(lane_counts.count(1));
  EXPECT_TRUE(lane_counts.count(2));
}

TEST(BundledNetwork, LaneShapesLieInsideBoundary) {
  const auto& b = bundled().boundary_m;
  for (const Edge* edge : bundled().passengerEdges())
    for (const Lane& lane : edge->lanes) {
      ASSERT_GE(lane.shape.size(), 2u) << lane.id;
      for (const auto& p : lane.shape) {
        EXPECT_GE(p.x(), b[0] - 10);
        EXPECT_LE(p.x(), b[2] + 10);
        EXPECT_GE(p.y(), b[1] - 10);
        EXPECT_LE(p.y(), b[3] + 10);
      }
    }
}

}  // namespace
}  // namespace standoff::sumo_net
