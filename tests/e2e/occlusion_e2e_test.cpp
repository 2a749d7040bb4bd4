// radar.occlusion end to end, on real SUMO: buildings generated between the bundled network's
// roads, from an OSM file through polyconvert, and from a .sumocfg's polygon files; a blocked
// look is a missed detection, and bad building data is bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "e2e/cli_harness.h"
#include "e2e/frames.h"
#include "record/buildings.h"
#include "record/timeseries.h"
#include "render/road_style.h"

namespace standoff::test {
namespace {

constexpr const char* kShortRun =
    "run --seed 5 --duration 150 --set control.warmup_s=30 --set traffic.warmup_s=60 "
    "--no-progress";

TEST(Occlusion, GeneratedBlocksHideSomeLooksOnTheBundledNetwork) {
  const std::string open_sky = freshDir("occlusion_off");
  const std::string city = freshDir("occlusion_generated");
  const std::string args = std::string(kShortRun) + " --set uav.altitude_m=100";
  ASSERT_EQ(runStandoff(args + " --out " + open_sky).exit_code, 0);
  const CliResult r = runStandoff(args + " --set radar.occlusion=true --out " + city);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("generated"), std::string::npos) << r.err;  // says where they came from
  const nlohmann::json off = readJson(open_sky + "/summary.json");
  const nlohmann::json on = readJson(city + "/summary.json");
  EXPECT_TRUE(off["buildings"].is_null());
  EXPECT_EQ(on["buildings"]["source"], "generated");
  EXPECT_GT(on["buildings"]["count"].get<int>(), 100);
  for (const char* law : {"nmpc", "lvfg"}) {
    EXPECT_EQ(off["guidance"][law]["blocked_frac"].get<double>(), 0.0) << law;
    const double blocked = on["guidance"][law]["blocked_frac"].get<double>();
    const double measured = on["guidance"][law]["measured_frac"].get<double>();
    EXPECT_GT(blocked, 0.02) << law;
    EXPECT_LT(blocked, 0.9) << law;
    EXPECT_NEAR(measured + blocked, 1.0, 1e-9) << law;  // every other look returns the car
    EXPECT_TRUE(on["guidance"][law]["target_rmse_m"].is_number()) << law;
  }
  // A blocked look has no return in the record.
  int blocked_rows = 0;
  for (const auto& row : record::readTimeseries(city + "/timeseries.csv")) {
    if (!row.blocked) continue;
    ++blocked_rows;
    ASSERT_FALSE(row.measured) << "t " << row.t;
    ASSERT_TRUE(std::isnan(row.range_m)) << "t " << row.t;
  }
  EXPECT_GT(blocked_rows, 0);
}

TEST(Occlusion, TheVideoDrawsTheBuildingsLiveAndWhenRedrawn) {
  const std::string base = freshDir("occlusion_video");
  const CliResult r = runStandoff(
      "run --seed 3 --duration 40 --set control.warmup_s=10 --set traffic.warmup_s=30 "
      "--set radar.occlusion=true --set uav.altitude_m=100 --no-progress --video --size 640x360 "
      "--speed 10 --frames " +
      base + "/live --out " + base + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto buildings = record::readBuildings(base + "/run/buildings.csv");
  EXPECT_EQ(static_cast<int>(buildings.size()),
            readJson(base + "/run/summary.json")["buildings"]["count"].get<int>());
  EXPECT_GT(pixelsOf(render::style::kBuilding, base + "/live"), 1000);
  // `standoff render` redraws the same frames from the record, buildings and blocked looks
  // included.
  const CliResult redrawn =
      runStandoff("render " + base + "/run --size 640x360 --speed 10 --frames " + base +
                  "/redrawn --out " + base + "/redrawn.mp4");
  ASSERT_EQ(redrawn.exit_code, 0) << redrawn.err;
  const auto live = framesIn(base + "/live");
  const auto offline = framesIn(base + "/redrawn");
  ASSERT_EQ(live.size(), offline.size());
  for (size_t i = 0; i < live.size(); i += 5)
    EXPECT_EQ(readFile(live[i]), readFile(offline[i])) << live[i];
}

TEST(Occlusion, OsmBuildingsComeThroughPolyconvert) {
  const std::string dir = freshDir("occlusion_osm");
  const CliResult r = runStandoff(
      "run --no-progress --duration 60 --set control.warmup_s=10 "
      "--set traffic.target_min_route_m=200 --set radar.occlusion=true --osm " +
      std::string(STANDOFF_TEST_DATA_DIR) + "/osm/tiny_buildings.osm --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(dir + "/summary.json");
  EXPECT_EQ(s["buildings"]["source"], "osm");
  EXPECT_EQ(s["buildings"]["count"], 4);
}

// PREFIX.poly.xml holding `polygons` and PREFIX.sumocfg running the bundled network with it as
// an additional file; returns the .sumocfg's path.
std::string writeSumocfgWithPolygons(const std::string& prefix, const std::string& polygons) {
  writeFile(prefix + ".poly.xml", "<additional>" + polygons + "</additional>\n");
  writeFile(prefix + ".sumocfg", "<configuration><input><net-file value=\"" +
                                     std::string(STANDOFF_SOURCE_DIR) +
                                     "/sumo_net/default/urban.net.xml.gz\"/><additional-files "
                                     "value=\"" +
                                     prefix + ".poly.xml\"/></input></configuration>\n");
  return prefix + ".sumocfg";
}

TEST(Occlusion, ATowerOverTheCityFromTheSumocfgHidesEveryLook) {
  const std::string dir = freshDir("occlusion_sumocfg");
  const std::string sumocfg = writeSumocfgWithPolygons(
      dir + "_city",
      "<poly id=\"tower\" type=\"building\" shape=\"-1e5,-1e5 1e5,-1e5 1e5,1e5 -1e5,1e5\">"
      "<param key=\"height\" value=\"400\"/></poly>");
  const CliResult r = runStandoff(
      "run --no-progress --duration 60 --set control.warmup_s=10 "
      "--set radar.occlusion=true --sumocfg " +
      sumocfg + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(dir + "/summary.json");
  EXPECT_EQ(s["buildings"]["source"], "sumocfg");
  for (const char* law : {"nmpc", "lvfg"}) {
    EXPECT_EQ(s["guidance"][law]["measured_frac"].get<double>(), 0.0) << law;
    EXPECT_EQ(s["guidance"][law]["blocked_frac"].get<double>(), 1.0) << law;
    // Never seen: no estimate, so the tracking metrics are null, never 0.
    EXPECT_TRUE(s["guidance"][law]["target_rmse_m"].is_null()) << law;
  }
}

TEST(Occlusion, BadBuildingDataAndANetworkLessReplayAreRefused) {
  const std::string dir = freshDir("occlusion_bad");
  const std::string sumocfg = writeSumocfgWithPolygons(
      dir + "_bad", "<poly id=\"b9\" type=\"building\" shape=\"0,0 1,zz\"/>");
  const CliResult bad = runStandoff(
      "run --no-progress --duration 60 --set radar.occlusion=true "
      "--sumocfg " +
      sumocfg + " --out " + dir);
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("b9"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("_bad.poly.xml"), std::string::npos) << bad.err;

  std::string csv = "t,x,y\n";
  for (int k = 0; k <= 100; ++k)
    csv += std::to_string(0.5 * k) + "," + std::to_string(5.0 * k) + ",0\n";
  writeFile(dir + "_drive.csv", csv);
  const CliResult replay = runStandoff(
      "run --no-progress --duration 40 --set radar.occlusion=true "
      "--trajectory " +
      dir + "_drive.csv --out " + dir);
  EXPECT_EQ(replay.exit_code, 2) << replay.err;
  EXPECT_NE(replay.err.find("radar.occlusion"), std::string::npos) << replay.err;
}

}  // namespace
}  // namespace standoff::test
