#include "sumo_net/osm_import.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sumo_net/road_network.h"
#include "sumo_net/temp_dir.h"

namespace standoff::sumo_net {
namespace {

using test::TempDir;

const std::string kTinyOsm = std::string(STANDOFF_TEST_DATA_DIR) + "/osm/tiny.osm";

// Runs netconvert (a real conversion): the caching tests share one.
class OsmImport : public ::testing::Test {
 protected:
  TempDir dir_;
};

TEST_F(OsmImport, ConvertsTinyGridToPassengerNetwork) {
  const std::string net_path = convertOsm(kTinyOsm, dir_.file("cache"));
  const RoadNetwork net = loadRoadNetwork(net_path);
  // 3 x 3 grid: 12 two-way street segments = 24 edges, minus those geometry.remove may merge.
  EXPECT_GE(net.passengerEdges().size(), 8u);
  const auto& b = net.boundary_m;
  EXPECT_NEAR(b[2] - b[0], 220.0, 30.0);
  EXPECT_NEAR(b[3] - b[1], 222.0, 30.0);
}

TEST_F(OsmImport, SecondCallUsesCacheWithoutConverting) {
  const std::string first = convertOsm(kTinyOsm, dir_.file("cache"));
  // Mark the cached file: a reconversion would overwrite the mark.
  const auto stamp = std::filesystem::last_write_time(first) - std::chrono::hours(1);
  std::filesystem::last_write_time(first, stamp);
  const std::string second = convertOsm(kTinyOsm, dir_.file("cache"));
  EXPECT_EQ(first, second);
  EXPECT_EQ(std::filesystem::last_write_time(second), stamp);
}

TEST_F(OsmImport, CacheNameFollowsContentNotFileName) {
  std::filesystem::copy_file(kTinyOsm, dir_.file("renamed.osm"));
  const std::string a = convertOsm(kTinyOsm, dir_.file("cache"));
  const std::string b = convertOsm(dir_.file("renamed.osm"), dir_.file("cache"));
  EXPECT_EQ(a, b);
}

TEST_F(OsmImport, NetconvertFailureQuotesItsError) {
  std::ofstream(dir_.file("empty.osm")) << "<osm version=\"0.6\"></osm>\n";
  try {
    convertOsm(dir_.file("empty.osm"), dir_.file("cache"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(dir_.file("empty.osm")), std::string::npos) << message;
    EXPECT_NE(message.find("Error:"), std::string::npos) << message;
  }
  // No half-written network is left in the cache.
  for (const auto& entry : std::filesystem::directory_iterator(dir_.file("cache")))
    EXPECT_EQ(entry.path().string().find(".net.xml"), std::string::npos) << entry.path();
}

TEST_F(OsmImport, MissingOsmFileIsReported) {
  try {
    convertOsm(dir_.file("nowhere.osm"), dir_.file("cache"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos);
  }
}

TEST_F(OsmImport, TypemapChangesTheCacheKeyAndMissingOneIsReported) {
  // A typemap that redefines a default type: the same OSM file then converts anew.
  std::ofstream(dir_.file("narrow.typ.xml"))
      << "<types><type id=\"highway.residential\" numLanes=\"1\" speed=\"8\" priority=\"3\" "
         "oneway=\"false\"/></types>\n";
  const std::string plain = convertOsm(kTinyOsm, dir_.file("cache"));
  const std::string typed = convertOsm(kTinyOsm, dir_.file("cache"), {dir_.file("narrow.typ.xml")});
  EXPECT_NE(plain, typed);
  try {
    convertOsm(kTinyOsm, dir_.file("cache"), {dir_.file("nope.typ.xml")});
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.typ.xml"), std::string::npos) << e.what();
  }
}

TEST_F(OsmImport, MissingNetconvertIsNamedAndLeavesNoTemporary) {
  const char* saved = std::getenv("PATH");
  const std::string path = saved ? saved : "";
  ::setenv("PATH", dir_.file("no-programs-here").c_str(), 1);
  std::string message;
  try {
    convertOsm(kTinyOsm, dir_.file("cache"));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_NE(message.find("netconvert"), std::string::npos) << message;
  EXPECT_NE(message.find(kTinyOsm), std::string::npos) << message;
  for (const auto& entry : std::filesystem::directory_iterator(dir_.file("cache")))
    EXPECT_EQ(entry.path().filename().string().find(".net.xml.gz"), std::string::npos)
        << entry.path();
}

TEST(Fnv1aHex, MatchesReferenceValues) {
  EXPECT_EQ(fnv1aHex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1aHex("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace standoff::sumo_net
