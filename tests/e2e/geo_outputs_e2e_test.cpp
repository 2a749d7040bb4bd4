// On a geo-referenced network (an OSM import) a run speaks GIS: lon/lat columns in
// timeseries.csv and DIR/tracks.geojson, checked by tools that are not standoff's own (sumolib
// with pyproj, python3-geojson: tests/e2e/check_geo_outputs.py). A network without a
// projection gets neither, and says so in summary.json.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

const std::string kTinyOsm = std::string(STANDOFF_TEST_DATA_DIR) + "/osm/tiny.osm";

std::string convertedNet(const std::string& run_dir) {
  for (const auto& entry : fs::directory_iterator(run_dir + "/sumo"))
    if (entry.path().string().find(".net.xml") != std::string::npos) return entry.path().string();
  return "";
}

TEST(GeoOutputs, AnOsmRunWritesLonLatAndGeoJsonThatGisToolsRead) {
  const std::string out = freshDir("geo_run");
  const CliResult r = runStandoff("run --no-progress --osm " + kTinyOsm +
                                  " --duration 60 --seed 3 --set control.warmup_s=10 "
                                  "--set traffic.target_min_route_m=200 --out " +
                                  out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(readJson(out + "/summary.json")["network"]["geo_referenced"].get<bool>());
  const std::string header = readFile(out + "/timeseries.csv").substr(0, 400);
  EXPECT_NE(header.find(",lon,lat,target_lon,target_lat,est_lon,est_lat\n"), std::string::npos)
      << header;
  const std::string net = convertedNet(out);
  ASSERT_FALSE(net.empty());
  // Debian's python3 (python3-geojson and python3-pyproj live there), not another on PATH.
  const std::string cmd = "/usr/bin/python3 " + std::string(STANDOFF_SOURCE_DIR) +
                          "/tests/e2e/check_geo_outputs.py " + out + " " + net + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(GeoOutputs, ANetworkWithoutProjectionHasNoGeoOutputs) {
  const std::string out = freshDir("plain_run");
  const CliResult r =
      runStandoff("run --no-progress --duration 20 --set control.warmup_s=5 --seed 3 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(readJson(out + "/summary.json")["network"]["geo_referenced"].get<bool>());
  EXPECT_FALSE(fs::exists(out + "/tracks.geojson"));
  EXPECT_EQ(readFile(out + "/timeseries.csv").substr(0, record::timeseriesHeader().size() + 1),
            record::timeseriesHeader() + "\n");
}

TEST(GeoOutputs, AProjectionProjCannotUseIsBadInputBeforeAnythingIsWritten) {
  const std::string dir = freshDir("bad_projection");
  const std::string out = dir + "/out";
  // The bundled network's own text with a projection that PROJ does not know.
  const std::string cmd = "zcat " + std::string(STANDOFF_SOURCE_DIR) +
                          "/sumo_net/default/urban.net.xml.gz | sed 's/projParameter=\"[^\"]*\"/"
                          "projParameter=\"+proj=nosuchprojection\"/' > " +
                          dir + "/bad.net.xml";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const CliResult r =
      runStandoff("run --no-progress --duration 20 --net " + dir + "/bad.net.xml --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.net.xml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("projParameter"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace standoff::test
