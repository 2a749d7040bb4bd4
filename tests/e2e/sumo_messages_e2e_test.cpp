// SUMO's own reason reaches the user: what SUMO refuses at load ends the run with exit 3 and one
// line quoting SUMO's first error, and `run --check` (SUMO loaded and closed at once) refuses the
// same inputs with exit 2. And the OpenStreetMap import: --osm-typemap, and --check leaving
// nothing on disk.
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// A 3x3 grid of 200 m edges (A0..C2), made once for the suite by netgenerate.
class SumoMessages : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    grid_dir_ = new std::string(freshDir("sumo_messages_grid"));
    const std::string cmd = "netgenerate --grid --grid.number 3 --grid.length 200 -o " +
                            *grid_dir_ + "/grid.net.xml >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*grid_dir_);
    delete grid_dir_;
  }
  void SetUp() override { dir_ = freshDir("sumo_messages"); }

  static std::string grid() { return *grid_dir_ + "/grid.net.xml"; }
  std::string file(const std::string& name, const std::string& text) const {
    writeFile(dir_ + "/" + name, text);
    return dir_ + "/" + name;
  }
  // A SUMO configuration of the grid with these route and additional files.
  std::string config(const std::string& routes, const std::string& additionals = "") const {
    std::string input = "<net-file value=\"" + grid() + "\"/>";
    if (!routes.empty()) input += "<route-files value=\"" + routes + "\"/>";
    if (!additionals.empty()) input += "<additional-files value=\"" + additionals + "\"/>";
    return file("run.sumocfg", "<configuration><input>" + input + "</input></configuration>");
  }
  std::string out() const { return dir_ + "/out"; }

  // The run fails with `exit_code` and one line quoting SUMO; --check refuses with exit 2 and the
  // same quote; neither leaves a summary.
  void expectSumoQuoted(const std::string& inputs, int exit_code, const std::string& quote) {
    const std::string common = " --no-progress --duration 20 --set traffic.target_min_route_m=300";
    const CliResult run = runStandoff("run " + inputs + common + " --out " + out());
    EXPECT_FALSE(run.signalled);
    EXPECT_EQ(run.exit_code, exit_code) << run.err;
    EXPECT_NE(run.err.find(quote), std::string::npos) << run.err;
    EXPECT_EQ(lineCount(run.err), 1) << "SUMO's own lines must not reach stderr:\n" << run.err;
    EXPECT_EQ(run.err.find("Process Error"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out() + "/summary.json"));

    const std::string check_out = dir_ + "/check_out";
    const CliResult check = runStandoff("run --check " + inputs + common + " --out " + check_out);
    EXPECT_EQ(check.exit_code, 2) << check.err;
    EXPECT_NE(check.err.find("SUMO cannot load the inputs: " + quote.substr(quote.find("Error:"))),
              std::string::npos)
        << check.err;
    EXPECT_EQ(lineCount(check.err), 1) << check.err;
    EXPECT_FALSE(fs::exists(check_out));
  }

  static std::string* grid_dir_;
  std::string dir_;
};
std::string* SumoMessages::grid_dir_ = nullptr;

TEST_F(SumoMessages, UnknownVehicleTypeInTheRoutes) {
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" type=\"bus2\" depart=\"0\">"
                                  "<route edges=\"A0A1 A1A2\"/></vehicle></routes>");
  expectSumoQuoted(
      "--sumocfg " + config(routes), 3,
      "SUMO could not load: Error: The vehicle type 'bus2' for vehicle 'v1' is not known.");
}

TEST_F(SumoMessages, UnknownEdgeInARoute) {
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" depart=\"0\">"
                                  "<route edges=\"nosuchedge A1A2\"/></vehicle></routes>");
  expectSumoQuoted("--sumocfg " + config(routes), 3,
                   "SUMO could not load: Error: The edge 'nosuchedge' within the route for "
                   "vehicle 'v1' is not known. The route can not be build.");
}

TEST_F(SumoMessages, AdditionalOnAnUnknownLane) {
  // libsumo throws a bare "Process Error" here; the reason is only in SUMO's console output.
  const std::string additional =
      file("stops.add.xml",
           "<additional><busStop id=\"bs\" lane=\"nolane_0\" startPos=\"0\" endPos=\"10\"/>"
           "</additional>");
  expectSumoQuoted("--sumocfg " + config("", additional), 3,
                   "SUMO could not load: Error: The lane nolane_0 to use within the busStop 'bs' "
                   "is not known.");
}

TEST_F(SumoMessages, AdditionalThatIsNotWellFormedXml) {
  const std::string additional =
      file("broken.add.xml", "<additional><vType id=\"x\" </additional>");
  expectSumoQuoted("--sumocfg " + config("", additional), 3,
                   "SUMO could not load: Error: unterminated start tag 'vType' In file");
}

TEST_F(SumoMessages, NetworkSumoRefusesThoughOurReaderReadsIt) {
  // An edge from a junction that does not exist: our reader needs only lanes and shapes.
  std::string net = readFile(grid());
  const std::string from = "edge id=\"A0A1\" from=\"A0\"";
  ASSERT_NE(net.find(from), std::string::npos);
  net.replace(net.find(from), from.size(), "edge id=\"A0A1\" from=\"Z9\"");
  expectSumoQuoted("--net " + file("bad.net.xml", net), 3,
                   "SUMO could not load: Error: Unknown from-node 'Z9' for edge 'A0A1'.");
}

TEST_F(SumoMessages, BatchPreflightStopsOnWhatSumoRefuses) {
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" type=\"bus2\" depart=\"0\">"
                                  "<route edges=\"A0A1 A1A2\"/></vehicle></routes>");
  // The first run is the preflight: with --jobs 2 the run started beside it is stopped.
  for (const char* jobs : {"1", "2"}) {
    const std::string dir = out() + "/jobs" + jobs;
    const CliResult r = runStandoff("batch --sumocfg " + config(routes) + " --jobs " + jobs +
                                    " --runs 3 --duration 20 --no-progress --set "
                                    "traffic.target_min_route_m=300 --out " +
                                    dir);
    EXPECT_EQ(r.exit_code, 2) << jobs << ": " << r.err;
    EXPECT_NE(r.err.find("The vehicle type 'bus2' for vehicle 'v1' is not known."),
              std::string::npos)
        << r.err;
    for (const char* run : {"/runs/run-0", "/runs/run-1", "/batch.json", "/preflight"})
      EXPECT_FALSE(fs::exists(dir + run)) << jobs << ": " << run;
  }
}

TEST_F(SumoMessages, FailureWhileSteppingQuotesSumo) {
  // SUMO reads routes 200 s ahead in chunks, so a bad vehicle behind 300 s of good ones is met
  // while stepping past 200 s, not at load. Warm-ups of 190 s and 250 s meet it while the chase
  // advances and during the traffic warm-up; --check, which warms up as the run does, sees the
  // second only.
  std::string routes = "<routes>";
  for (int t = 0; t < 300; t += 5)
    routes += "<vehicle id=\"ok" + std::to_string(t) + "\" depart=\"" + std::to_string(t) +
              "\"><route edges=\"A0A1 A1A2\"/></vehicle>";
  routes +=
      "<vehicle id=\"late\" type=\"bus2\" depart=\"300\"><route edges=\"A0A1 A1A2\"/>"
      "</vehicle></routes>";
  const std::string cfg = config(file("r.rou.xml", routes));
  for (const std::string warmup : {"190", "250"}) {
    const CliResult r = runStandoff("run --sumocfg " + cfg +
                                    " --no-progress --duration 20 --set "
                                    "traffic.target_min_route_m=300 --set traffic.warmup_s=" +
                                    warmup + " --out " + out());
    EXPECT_EQ(r.exit_code, 3) << warmup << "\n" << r.err;
    EXPECT_NE(r.err.find("SUMO failed: Error: The vehicle type 'bus2' for vehicle 'late' is not "
                         "known."),
              std::string::npos)
        << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(out() + "/summary.json"));
  }
  const std::string check = "run --check --sumocfg " + cfg +
                            " --set traffic.target_min_route_m=300 --out " + out() +
                            "_check --set traffic.warmup_s=";
  const CliResult late = runStandoff(check + "190");
  EXPECT_EQ(late.exit_code, 0) << late.err;
  const CliResult early = runStandoff(check + "250");
  EXPECT_EQ(early.exit_code, 2) << early.err;
  EXPECT_NE(early.err.find("SUMO failed: Error: The vehicle type 'bus2' for vehicle 'late' is "
                           "not known."),
            std::string::npos)
      << early.err;
  EXPECT_FALSE(fs::exists(out() + "_check"));
}

TEST_F(SumoMessages, FollowedVehicleOnADisconnectedRouteIsRefused) {
  // Under --ignore-route-errors SUMO inserts v1 silently and it waits at the gap until it is
  // teleported: without this refusal the run "succeeded" following a parked car.
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" depart=\"0\">"
                                  "<route edges=\"A0A1 C2C1\"/></vehicle></routes>");
  const CliResult r = runStandoff("run --sumocfg " + config(routes) +
                                  " --target v1 --no-progress --duration 20 --out " + out());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--target v1: SUMO finds the vehicle's route not valid (no connection "
                       "between edge 'A0A1' and edge 'C2C1')"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(out() + "/summary.json"));
  const CliResult check = runStandoff("run --check --sumocfg " + config(routes) +
                                      " --target v1 --no-progress --out " + out() + "_check");
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_NE(check.err.find("no connection between edge 'A0A1' and edge 'C2C1'"), std::string::npos)
      << check.err;
}

TEST_F(SumoMessages, CheckRefusesWhatTheRunsTrafficStartRefuses) {
  // The roads are long enough in total, but no route on the grid is 1500 m long; and a followed
  // vehicle that never departs. Both are found only when the traffic starts.
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" depart=\"0\">"
                                  "<route edges=\"A0A1 A1A2\"/></vehicle></routes>");
  const std::string short_routes = "--net " + grid() + " --set traffic.target_min_route_m=1500";
  const std::string ghost = "--sumocfg " + config(routes) + " --target ghost";
  for (const std::string mode : {"run", "run --check"}) {
    const CliResult a =
        runStandoff(mode + " " + short_routes + " --no-progress --duration 20 --out " + out());
    EXPECT_EQ(a.exit_code, 2) << mode << "\n" << a.err;
    EXPECT_NE(a.err.find("traffic.target_min_route_m"), std::string::npos) << a.err;
    const CliResult b =
        runStandoff(mode + " " + ghost + " --no-progress --duration 20 --out " + out());
    EXPECT_EQ(b.exit_code, 2) << mode << "\n" << b.err;
    EXPECT_NE(b.err.find("--target ghost"), std::string::npos) << b.err;
  }
}

TEST_F(SumoMessages, CheckAcceptsWhatSumoLoads) {
  const std::string routes = file("r.rou.xml",
                                  "<routes><vehicle id=\"v1\" depart=\"0\">"
                                  "<route edges=\"A0A1 A1A2\"/></vehicle></routes>");
  const CliResult r = runStandoff("run --check --no-progress --sumocfg " + config(routes) +
                                  " --set traffic.target_min_route_m=300 --out " + out());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(SumoMessages, NetworkTooSmallForTheMinimumRouteNamesTheKey) {
  // 2x2 grid of 100 m: 800 m of road in all, less than the default 2000 m minimum route.
  const std::string net = dir_ + "/small.net.xml";
  ASSERT_EQ(std::system(("netgenerate --grid --grid.number 2 --grid.length 100 -o " + net +
                         " >/dev/null 2>&1")
                            .c_str()),
            0);
  for (const std::string mode : {"run", "run --check"}) {
    const CliResult r =
        runStandoff(mode + " --net " + net + " --no-progress --duration 20 --out " + out());
    EXPECT_EQ(r.exit_code, 2) << mode << "\n" << r.err;
    EXPECT_NE(r.err.find("traffic.target_min_route_m"), std::string::npos) << mode << r.err;
  }
}

// Six nodes, a closed raceway loop of about 9 km and a footway: nothing a passenger car may use
// under SUMO's default typemap (which keeps raceways for vClass vip only).
const char* kRacewayOsm = R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="standoff-test">
  <bounds minlat="48.0000" minlon="11.0000" maxlat="48.0200" maxlon="11.0300"/>
  <node id="1" lat="48.0000" lon="11.0000"/>
  <node id="2" lat="48.0000" lon="11.0150"/>
  <node id="3" lat="48.0000" lon="11.0300"/>
  <node id="4" lat="48.0200" lon="11.0300"/>
  <node id="5" lat="48.0200" lon="11.0150"/>
  <node id="6" lat="48.0200" lon="11.0000"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="5"/><nd ref="6"/>
    <nd ref="1"/><tag k="highway" v="raceway"/></way>
  <way id="11"><nd ref="2"/><nd ref="5"/><tag k="highway" v="footway"/></way>
</osm>
)";
const char* kRacewayTypemap = R"(<types>
  <type id="highway.raceway" numLanes="1" speed="30" priority="15" oneway="false"
        allow="passenger"/>
</types>
)";

TEST_F(SumoMessages, RacewayMapHasNoRoadWithoutATypemap) {
  const std::string osm = file("race.osm", kRacewayOsm);
  const CliResult r =
      runStandoff("run --osm " + osm + " --no-progress --duration 20 --out " + out());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("No edges loaded"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--osm-typemap"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
}

TEST_F(SumoMessages, RacewayMapRunsWithATypemapThatKeepsRaceways) {
  const std::string osm = file("race.osm", kRacewayOsm);
  const std::string typemap = file("raceway.typ.xml", kRacewayTypemap);
  const CliResult r = runStandoff("run --osm " + osm + " --osm-typemap " + typemap +
                                  " --no-progress --duration 20 --guidance lvfg --set "
                                  "traffic.period_s=0 --out " +
                                  out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = readJson(out() + "/summary.json");
  EXPECT_GT(summary["network"]["edges"].get<int>(), 0);
  // The conversion is cached beside the run's SUMO files.
  bool cached = false;
  for (const auto& entry : fs::directory_iterator(out() + "/sumo"))
    cached |= entry.path().filename().string().rfind("osm-", 0) == 0 &&
              entry.path().string().find(".net.xml.gz") != std::string::npos;
  EXPECT_TRUE(cached);
}

TEST_F(SumoMessages, ABatchOnAnOsmMapConvertsItOnceForAllItsRuns) {
  const std::string osm = file("race.osm", kRacewayOsm);
  const std::string typemap = file("raceway.typ.xml", kRacewayTypemap);
  const CliResult r = runStandoff("batch --osm " + osm + " --osm-typemap " + typemap +
                                  " --runs 3 --jobs 2 --duration 20 --guidance lvfg --set "
                                  "traffic.period_s=0 --no-progress --out " +
                                  out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream log(out() + "/runs.jsonl");
  int ok = 0;
  for (std::string line; std::getline(log, line);)
    ok += nlohmann::json::parse(line)["status"] == "ok";
  EXPECT_EQ(ok, 3);
  int networks = 0;
  for (const auto& entry : fs::directory_iterator(out() + "/osm-cache"))
    networks += entry.path().string().find(".net.xml.gz") != std::string::npos;
  EXPECT_EQ(networks, 1);
}

TEST_F(SumoMessages, CheckWithOsmCreatesNothingOnDisk) {
  const std::string osm = file("race.osm", kRacewayOsm);
  const std::string typemap = file("raceway.typ.xml", kRacewayTypemap);
  // The conversion goes to a temporary directory; point TMPDIR at one we can inspect.
  const std::string tmp = dir_ + "/tmp";
  fs::create_directories(tmp);
  const char* old_tmpdir = std::getenv("TMPDIR");
  const std::string saved = old_tmpdir ? old_tmpdir : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const CliResult ok = runStandoff("run --check --osm " + osm + " --osm-typemap " + typemap +
                                   " --no-progress --out " + out());
  const CliResult refused =
      runStandoff("run --check --osm " + osm + " --no-progress --out " + out());
  if (old_tmpdir)
    ::setenv("TMPDIR", saved.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("No edges loaded"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out()));
  for (const auto& entry : fs::directory_iterator(tmp))
    EXPECT_NE(entry.path().filename().string().rfind("standoff-", 0), 0u)
        << "left behind: " << entry.path();
}

TEST_F(SumoMessages, MissingTypemapIsRefusedBeforeAnythingRuns) {
  const std::string osm = file("race.osm", kRacewayOsm);
  for (const std::string mode : {"run", "run --check"}) {
    const CliResult r = runStandoff(mode + " --osm " + osm + " --osm-typemap " + dir_ +
                                    "/nope.typ.xml --no-progress --out " + out());
    EXPECT_EQ(r.exit_code, 2) << mode << "\n" << r.err;
    EXPECT_NE(r.err.find("--osm-typemap"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nope.typ.xml"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out()));
  }
}

TEST_F(SumoMessages, TypemapWithoutOsmIsRefused) {
  const std::string typemap = file("raceway.typ.xml", kRacewayTypemap);
  const CliResult r = runStandoff("run --net " + grid() + " --osm-typemap " + typemap +
                                  " --no-progress --out " + out());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--osm-typemap needs --osm"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace standoff::test
