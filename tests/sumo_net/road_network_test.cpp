#include "sumo_net/road_network.h"

#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "sumo_net/small_net.h"
#include "sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

using test::smallNetXml;
using test::TempDir;
using test::writeText;

const Edge* findEdge(const RoadNetwork& net, const std::string& id) {
  for (const Edge& edge : net.edges)
    if (edge.id == id) return &edge;
  return nullptr;
}

// The message of the runtime_error loadRoadNetwork throws, or "" if it does not throw.
std::string loadError(const std::string& path) {
  try {
    loadRoadNetwork(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LoadRoadNetwork, ReadsEdgesLanesAndAttributes) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), smallNetXml());
  const RoadNetwork net = loadRoadNetwork(dir.file("small.net.xml"));
  ASSERT_EQ(net.edges.size(), 3u);
  const Edge* road = findEdge(net, "road");
  ASSERT_NE(road, nullptr);
  EXPECT_EQ(road->type, "main");
  EXPECT_EQ(road->priority, 3);
  EXPECT_DOUBLE_EQ(road->length_m, 98.0);
  EXPECT_DOUBLE_EQ(road->speed_mps, 13.89);  // maximum over lanes
  ASSERT_EQ(road->lanes.size(), 2u);
  EXPECT_EQ(road->lanes[0].id, "road_0");
  EXPECT_DOUBLE_EQ(road->lanes[0].width_m, 3.5);
  EXPECT_DOUBLE_EQ(road->lanes[1].width_m, 3.2);  // SUMO default when absent
  ASSERT_EQ(road->lanes[0].shape.size(), 2u);
  EXPECT_DOUBLE_EQ(road->lanes[0].shape[1].x(), 98.0);
  EXPECT_DOUBLE_EQ(road->lanes[0].shape[1].y(), -4.8);
}

TEST(LoadRoadNetwork, FlagsInternalEdges) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), smallNetXml());
  const RoadNetwork net = loadRoadNetwork(dir.file("small.net.xml"));
  EXPECT_TRUE(findEdge(net, ":J1_0")->internal);
  EXPECT_FALSE(findEdge(net, "road")->internal);
  EXPECT_EQ(net.nonInternalEdgeCount(), 2);
}

TEST(LoadRoadNetwork, PassengerEdgesExcludeInternalAndClosedEdges) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), smallNetXml());
  const RoadNetwork net = loadRoadNetwork(dir.file("small.net.xml"));
  EXPECT_FALSE(findEdge(net, "footway")->passenger_allowed);
  const auto edges = net.passengerEdges();
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0]->id, "road");
}

TEST(LoadRoadNetwork, ReadsJunctionsAndSkipsInternalOnes) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), smallNetXml());
  const RoadNetwork net = loadRoadNetwork(dir.file("small.net.xml"));
  ASSERT_EQ(net.junctions.size(), 3u);
  EXPECT_EQ(net.junctions[1].id, "J1");
  EXPECT_EQ(net.junctions[1].type, "traffic_light");
  EXPECT_DOUBLE_EQ(net.junctions[1].position.x(), 100.0);
  EXPECT_EQ(net.junctions[1].shape.size(), 4u);
  EXPECT_TRUE(net.junctions[2].shape.empty());
}

TEST(LoadRoadNetwork, ReadsConvBoundary) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), smallNetXml());
  const RoadNetwork net = loadRoadNetwork(dir.file("small.net.xml"));
  EXPECT_DOUBLE_EQ(net.boundary_m[0], -10.0);
  EXPECT_DOUBLE_EQ(net.boundary_m[1], -5.0);
  EXPECT_DOUBLE_EQ(net.boundary_m[2], 190.0);
  EXPECT_DOUBLE_EQ(net.boundary_m[3], 95.0);
  EXPECT_EQ(net.path, dir.file("small.net.xml"));
}

TEST(LoadRoadNetwork, ReadsGzippedFileWhateverItsName) {
  TempDir dir;
  const std::string path = dir.file("compressed.net.xml");  // no .gz: told by magic bytes
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  const std::string xml = smallNetXml();
  ASSERT_EQ(gzwrite(file, xml.data(), static_cast<unsigned>(xml.size())),
            static_cast<int>(xml.size()));
  gzclose(file);
  const RoadNetwork net = loadRoadNetwork(path);
  EXPECT_EQ(net.edges.size(), 3u);
  EXPECT_EQ(net.passengerEdges().size(), 1u);
}

TEST(LoadRoadNetwork, MissingFileErrorNamesFile) {
  const std::string message = loadError("/nonexistent/dir/city.net.xml");
  EXPECT_THAT(message, ::testing::HasSubstr("/nonexistent/dir/city.net.xml"));
  EXPECT_THAT(message, ::testing::HasSubstr("does not exist"));
}

TEST(LoadRoadNetwork, DirectoryIsReportedAsSuch) {
  TempDir dir;
  EXPECT_THAT(loadError(dir.path().string()), ::testing::HasSubstr("is a directory"));
}

TEST(LoadRoadNetwork, NonXmlFileErrorQuotesParser) {
  TempDir dir;
  writeText(dir.file("junk.net.xml"), "this is not <xml at all");
  const std::string message = loadError(dir.file("junk.net.xml"));
  EXPECT_THAT(message, ::testing::HasSubstr(dir.file("junk.net.xml")));
  EXPECT_THAT(message, ::testing::HasSubstr("not valid XML"));
}

TEST(LoadRoadNetwork, XmlThatIsNotANetIsRejected) {
  TempDir dir;
  writeText(dir.file("trips.xml"), "<routes><trip id=\"a\" depart=\"0\"/></routes>");
  const std::string message = loadError(dir.file("trips.xml"));
  EXPECT_THAT(message, ::testing::HasSubstr(dir.file("trips.xml")));
  EXPECT_THAT(message, ::testing::HasSubstr("not a SUMO network"));
  EXPECT_THAT(message, ::testing::HasSubstr("<routes>"));
}

TEST(LoadRoadNetwork, NetWithoutEdgesIsRejected) {
  TempDir dir;
  writeText(dir.file("empty.net.xml"),
            "<net version=\"1.9\"><location convBoundary=\"0,0,1,1\"/></net>");
  EXPECT_THAT(loadError(dir.file("empty.net.xml")), ::testing::HasSubstr("without any <edge>"));
}

TEST(LoadRoadNetwork, NetWithoutPassengerEdgesLoadsWithNone) {
  TempDir dir;
  writeText(dir.file("walk.net.xml"),
            "<net><edge id=\"w\"><lane id=\"w_0\" allow=\"pedestrian\" shape=\"0,0 10,0\"/>"
            "</edge></net>");
  const RoadNetwork net = loadRoadNetwork(dir.file("walk.net.xml"));
  EXPECT_EQ(net.nonInternalEdgeCount(), 1);
  EXPECT_TRUE(net.passengerEdges().empty());
}

TEST(LoadRoadNetwork, AnEdgeIsDrivableWhenAnyLaneAdmitsPassengerCars) {
  // As SUMO's OSM import and netgenerate --sidewalks.guess write them: lane 0 a sidewalk, lane 1
  // a bus lane, lane 2 open to all but pedestrians.
  TempDir dir;
  writeText(dir.file("city.net.xml"),
            "<net><edge id=\"street\">"
            "<lane id=\"street_0\" allow=\"pedestrian\" shape=\"0,0 10,0\"/>"
            "<lane id=\"street_1\" allow=\"bus\" shape=\"0,3 10,3\"/>"
            "<lane id=\"street_2\" disallow=\"pedestrian\" shape=\"0,6 10,6\"/></edge>"
            "<edge id=\"busway\"><lane id=\"busway_0\" allow=\"pedestrian\" shape=\"0,0 0,10\"/>"
            "<lane id=\"busway_1\" allow=\"bus\" shape=\"3,0 3,10\"/></edge></net>");
  const RoadNetwork net = loadRoadNetwork(dir.file("city.net.xml"));
  EXPECT_TRUE(findEdge(net, "street")->passenger_allowed);
  EXPECT_FALSE(findEdge(net, "busway")->passenger_allowed);
  ASSERT_EQ(net.passengerEdges().size(), 1u);
  EXPECT_EQ(net.passengerEdges().front()->id, "street");
}

TEST(LoadRoadNetwork, MalformedShapeErrorNamesLine) {
  TempDir dir;
  writeText(dir.file("bad.net.xml"),
            "<net>\n<edge id=\"e\">\n<lane id=\"e_0\" shape=\"0,0 ten,0\"/></edge></net>");
  const std::string message = loadError(dir.file("bad.net.xml"));
  EXPECT_THAT(message, ::testing::HasSubstr("line 3"));
  EXPECT_THAT(message, ::testing::HasSubstr("shape"));
}

TEST(LoadRoadNetwork, CorruptGzipIsReported) {
  TempDir dir;
  writeText(dir.file("broken.net.xml.gz"), std::string("\x1f\x8b\x08\x00garbage-garbage", 20));
  const std::string message = loadError(dir.file("broken.net.xml.gz"));
  EXPECT_THAT(message, ::testing::HasSubstr(dir.file("broken.net.xml.gz")));
}

TEST(LoadRoadNetwork, ReadsWhichLightAndLinkIndexControlAConnection) {
  TempDir dir;
  std::string xml = smallNetXml();
  xml.replace(xml.find("</net>"), 6,
              R"(<connection from="road" to="footway" fromLane="1" toLane="0" via=":J1_0_0" )"
              R"(tl="J1" linkIndex="3" dir="s" state="o"/>
    <connection from="road" to="footway" fromLane="0" toLane="0" dir="s" state="M"/>
</net>)");
  writeText(dir.file("lit.net.xml"), xml);
  const RoadNetwork net = loadRoadNetwork(dir.file("lit.net.xml"));
  ASSERT_EQ(net.connections.size(), 2u);
  EXPECT_EQ(net.connections[0].tl, "J1");
  EXPECT_EQ(net.connections[0].link_index, 3);
  EXPECT_EQ(net.connections[0].via, ":J1_0_0");
  EXPECT_EQ(net.connections[1].tl, "");
  EXPECT_EQ(net.connections[1].link_index, -1);
}

}  // namespace
}  // namespace standoff::sumo_net
