// Buildings from SUMO polygon files and from OSM through polyconvert, and generated blocks.
#include "sumo_net/buildings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sumo_net/osm_import.h"
#include "sumo_net/road_network.h"
#include "tests/sumo_net/small_net.h"
#include "tests/sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

using test::TempDir;
using test::writeText;
using ::testing::HasSubstr;

constexpr const char* kPolygons = R"(<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <poly id="tall" type="building" shape="0,0 10,0 10,10 0,10 0,0">
        <param key="height" value="25 m"/>
    </poly>
    <poly id="flats" type="building.residential" shape="20,0 30,0 30,10 20,10">
        <param key="building:levels" value="5"/>
    </poly>
    <poly id="plain" type="building" shape="40,0 50,0 50,10"/>
    <poly id="park" type="landuse.grass" shape="60,0 70,0 70,10"/>
    <poi id="bench" type="amenity" x="1" y="2"/>
</additional>
)";

TEST(Buildings, PolygonsOfBuildingTypesWithTheirHeights) {
  TempDir dir;
  writeText(dir.file("city.poly.xml"), kPolygons);
  const auto buildings = readBuildings(dir.file("city.poly.xml"), 12.0);
  ASSERT_EQ(buildings.size(), 3u);  // the park is not a building
  EXPECT_EQ(buildings[0].height_m, 25.0);
  EXPECT_EQ(buildings[0].footprint.size(), 4u);  // SUMO's closing point dropped
  EXPECT_EQ(buildings[1].height_m, 5 * kStoreyHeightM);
  EXPECT_EQ(buildings[2].height_m, 12.0);  // no height given: the default
}

TEST(Buildings, BadBuildingDataIsRefusedNamingTheFileAndTheBuilding) {
  TempDir dir;
  writeText(dir.file("bad.xml"),
            "<additional><poly id=\"b7\" type=\"building\" shape=\"0,0 1,x\"/></additional>");
  try {
    readBuildings(dir.file("bad.xml"), 10.0);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.xml"));
    EXPECT_THAT(e.what(), HasSubstr("b7"));
  }
  writeText(dir.file("height.xml"),
            "<additional><poly id=\"h1\" type=\"building\" shape=\"0,0 1,0 1,1\">"
            "<param key=\"height\" value=\"tall\"/></poly></additional>");
  EXPECT_THROW(readBuildings(dir.file("height.xml"), 10.0), std::runtime_error);
  writeText(dir.file("junk.xml"), "<additional><poly");
  EXPECT_THROW(readBuildings(dir.file("junk.xml"), 10.0), std::runtime_error);
  // A file of vehicle types has no buildings and is no error.
  writeText(dir.file("types.xml"), "<additional><vType id=\"car\"/></additional>");
  EXPECT_TRUE(readBuildings(dir.file("types.xml"), 10.0).empty());
}

TEST(Buildings, OsmBuildingsArriveThroughPolyconvertWithHeightsOrLevels) {
  TempDir dir;
  const std::string osm = std::string(STANDOFF_TEST_DATA_DIR) + "/osm/tiny_buildings.osm";
  const std::string net = convertOsm(osm, dir.path().string());
  const std::string polygons = convertOsmBuildings(osm, net, dir.path().string());
  EXPECT_EQ(convertOsmBuildings(osm, net, dir.path().string()), polygons);  // cached
  const auto buildings = readBuildings(polygons, 10.0);
  ASSERT_EQ(buildings.size(), 4u);
  std::vector<double> heights;
  for (const auto& b : buildings) heights.push_back(b.height_m);
  EXPECT_THAT(heights, ::testing::UnorderedElementsAre(25.0, 15.0, 10.0, 3.0));
  // On the network's coordinates: inside its boundary.
  const RoadNetwork network = loadRoadNetwork(net);
  for (const auto& b : buildings)
    for (const auto& p : b.footprint) {
      EXPECT_GE(p.x(), network.boundary_m[0] - 1);
      EXPECT_LE(p.x(), network.boundary_m[2] + 1);
    }
}

TEST(Buildings, GeneratedBlocksKeepOffTheRoadsAndRepeat) {
  TempDir dir;
  writeText(dir.file("small.net.xml"), test::smallNetXml());
  const RoadNetwork network = loadRoadNetwork(dir.file("small.net.xml"));
  BlockOptions options;
  options.pitch_m = 20;
  options.side_m = 10;
  const auto blocks = generateBlocks(network, 3, options);
  ASSERT_FALSE(blocks.empty());
  for (const auto& b : blocks) {
    EXPECT_EQ(tracking::validateBuilding(b), "");
    EXPECT_GE(b.height_m, options.min_height_m);
    EXPECT_LE(b.height_m, options.max_height_m);
    // The lanes run along y = -4.8 and -1.6 (x 0..183): no corner comes near them.
    for (const auto& p : b.footprint)
      if (p.x() > -5 && p.x() < 190) {
        EXPECT_GT(std::abs(p.y() + 3.2), 1.6 + options.clearance_m);
      }
  }
  const auto again = generateBlocks(network, 3, options);
  ASSERT_EQ(again.size(), blocks.size());
  EXPECT_EQ(again[0].height_m, blocks[0].height_m);
  EXPECT_NE(generateBlocks(network, 4, options)[0].height_m, blocks[0].height_m);
}

}  // namespace
}  // namespace standoff::sumo_net
