#include "sumo_net/random_trips.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

using test::TempDir;

const RoadNetwork& bundled() {
  static const RoadNetwork net =
      loadRoadNetwork(std::string(STANDOFF_SOURCE_DIR) + "/sumo_net/default/urban.net.xml.gz");
  return net;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const Edge* findEdge(const RoadNetwork& net, const std::string& id) {
  for (const Edge& edge : net.edges)
    if (edge.id == id) return &edge;
  return nullptr;
}

TEST(RandomTrips, OneTripPerPeriodSortedByDeparture) {
  TripOptions options;
  options.begin_s = 10;
  options.end_s = 110;
  options.period_s = 2.0;
  const auto trips = makeRandomTrips(bundled(), options, 7);
  ASSERT_EQ(trips.size(), 50u);
  EXPECT_DOUBLE_EQ(trips.front().depart_s, 10.0);
  EXPECT_DOUBLE_EQ(trips.back().depart_s, 108.0);
  for (size_t i = 1; i < trips.size(); ++i) EXPECT_LT(trips[i - 1].depart_s, trips[i].depart_s);
}

TEST(RandomTrips, SameSeedGivesSameTrips) {
  const auto a = makeRandomTrips(bundled(), TripOptions{}, 42);
  const auto b = makeRandomTrips(bundled(), TripOptions{}, 42);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].from_edge, b[i].from_edge);
    EXPECT_EQ(a[i].to_edge, b[i].to_edge);
  }
}

TEST(RandomTrips, DifferentSeedsGiveDifferentTrips) {
  const auto a = makeRandomTrips(bundled(), TripOptions{}, 1);
  const auto b = makeRandomTrips(bundled(), TripOptions{}, 2);
  int same = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    same += a[i].from_edge == b[i].from_edge && a[i].to_edge == b[i].to_edge;
  EXPECT_LT(same, 5);
}

TEST(RandomTrips, UseOnlyPassengerEdgesFarEnoughApart) {
  TripOptions options;
  options.min_distance_m = 800;
  for (const Trip& trip : makeRandomTrips(bundled(), options, 3)) {
    const Edge* from = findEdge(bundled(), trip.from_edge);
    const Edge* to = findEdge(bundled(), trip.to_edge);
    ASSERT_NE(from, nullptr);
    ASSERT_NE(to, nullptr);
    EXPECT_TRUE(from->passenger_allowed && !from->internal) << trip.from_edge;
    EXPECT_TRUE(to->passenger_allowed && !to->internal) << trip.to_edge;
    EXPECT_GE((edgeMidpoint(*from) - edgeMidpoint(*to)).norm(), 800.0);
  }
}

TEST(RandomTrips, SkipsTripsWhenNoDestinationIsFarEnough) {
  TripOptions options;
  options.min_distance_m = 1e6;  // farther than any two edges of a 3 km city
  options.max_tries = 5;
  EXPECT_TRUE(makeRandomTrips(bundled(), options, 3).empty());
}

TEST(RandomTrips, ClosedNetworkGivesNoTrips) {
  RoadNetwork net;
  net.edges.push_back(Edge{});
  net.edges.back().id = "walk";  // passenger_allowed defaults to false
  EXPECT_TRUE(makeRandomTrips(net, TripOptions{}, 3).empty());
}

TEST(RandomTrips, InvalidOptionsNameTheField) {
  TripOptions options;
  options.period_s = 0;
  EXPECT_NE(options.validate().find("period_s"), std::string::npos);
  EXPECT_THROW(makeRandomTrips(bundled(), options, 1), std::invalid_argument);
  options = TripOptions{};
  options.end_s = -1;
  EXPECT_NE(options.validate().find("end_s"), std::string::npos);
  EXPECT_TRUE(TripOptions{}.validate().empty());
}

TEST(RandomTrips, WritesSumoTripsFileDeterministically) {
  TempDir dir;
  TripOptions options;
  options.end_s = 20;
  writeRandomTrips(bundled(), options, 9, dir.file("a.trips.xml"));
  writeRandomTrips(bundled(), options, 9, dir.file("b.trips.xml"));
  const std::string text = readAll(dir.file("a.trips.xml"));
  EXPECT_EQ(text, readAll(dir.file("b.trips.xml")));
  EXPECT_NE(text.find("<routes>"), std::string::npos);
  EXPECT_NE(text.find("<trip id=\"bg0\" depart=\"0.00\" from=\""), std::string::npos);
  EXPECT_NE(text.find("departLane=\"best\" departSpeed=\"max\"/>"), std::string::npos);
  // No temporary is left beside the two files.
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.trips.xml", "b.trips.xml"}));
}

TEST(RandomTrips, UnwritablePathThrowsNamingIt) {
  try {
    writeRandomTrips(bundled(), TripOptions{}, 1, "/nonexistent/dir/x.trips.xml");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.trips.xml"), std::string::npos);
  }
}

TEST(EdgeMidpoint, IsHalfwayAlongTheFirstLane) {
  Edge edge;
  edge.lanes.push_back(Lane{});
  edge.lanes[0].shape = {{0, 0}, {10, 0}, {10, 30}};
  const Eigen::Vector2d mid = edgeMidpoint(edge);
  EXPECT_DOUBLE_EQ(mid.x(), 10.0);
  EXPECT_DOUBLE_EQ(mid.y(), 10.0);
}

TEST(RandomPassengerEdgeOrder, IsAPermutationFixedBySeed) {
  const auto a = randomPassengerEdgeOrder(bundled(), 5);
  EXPECT_EQ(a, randomPassengerEdgeOrder(bundled(), 5));
  EXPECT_NE(a, randomPassengerEdgeOrder(bundled(), 6));
  EXPECT_EQ(std::set<std::string>(a.begin(), a.end()).size(), bundled().passengerEdges().size());
}

TEST(RandomTrips, MoreThanAMillionTripsAreRefusedBeforeAnyIsMade) {
  TripOptions options;
  options.end_s = 1000;
  options.period_s = 1e-9;  // a trillion departures
  EXPECT_NE(options.validate().find("period_s"), std::string::npos);
  EXPECT_THROW(makeRandomTrips(bundled(), options, 1), std::invalid_argument);
  options.period_s = 1e-3;  // exactly 1e6
  EXPECT_TRUE(options.validate().empty()) << options.validate();
}

}  // namespace
}  // namespace standoff::sumo_net
