// `sumo -c DIR/sumo/run.sumocfg` reproduces the run's traffic: plain SUMO, given only the folder
// a run wrote, drives the target where the run's timeseries.csv says it was, at every control
// step, within a car length (in fact within millimetres); the folder can be moved; the user's own
// files (additionals with vTypes) are kept.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

constexpr double kCarLength = 5;  // SUMO's default passenger car, and the sedan below
// The replay is exact; what remains is the centre derived from the front bumper on curves
// (millimetres). A metre is far inside the car length the issue asks for, and still fails at once
// when the replay's traffic drifts from the run's.
constexpr double kTolerance = 1;

struct FcdPoint {
  double x = 0, y = 0, angle_deg = 0;
};

// Replays DIR/sumo/run.sumocfg in plain SUMO from another folder (no SUMO_HOME, as a user runs
// it) and returns the target's front-bumper positions (SUMO's fcd convention) by SUMO time.
std::map<long, FcdPoint> replayTarget(const std::string& run_dir, const std::string& target) {
  const std::string fcd = freshDir("fcd") + "/fcd.xml";
  const std::string cmd = "cd / && env -u SUMO_HOME sumo -c " + run_dir +
                          "/sumo/run.sumocfg --fcd-output " + fcd + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(fcd.c_str()), tinyxml2::XML_SUCCESS) << fcd;
  std::map<long, FcdPoint> points;
  const auto* root = doc.RootElement();
  if (!root) return points;
  for (const auto* step = root->FirstChildElement("timestep"); step;
       step = step->NextSiblingElement("timestep"))
    for (const auto* v = step->FirstChildElement("vehicle"); v;
         v = v->NextSiblingElement("vehicle"))
      if (target == v->Attribute("id"))
        points[std::lround(step->DoubleAttribute("time") * 1000)] = {
            v->DoubleAttribute("x"), v->DoubleAttribute("y"), v->DoubleAttribute("angle")};
  return points;
}

// The largest distance, over every control step of the run, between where the run says the
// target was and where the replay drove it; infinity when the replay lacks a step.
double worstReplayGap(const std::string& run_dir) {
  const nlohmann::json summary = readJson(run_dir + "/summary.json");
  const std::string target = summary["target"]["id"];
  const auto fcd = replayTarget(run_dir, target);
  if (fcd.empty()) return INFINITY;
  // The run's t = 0 is its first truth, read after the step that inserted the car: SUMO's fcd
  // records that step under its own time, the first at which the car appears.
  const long first_ms = fcd.begin()->first;
  double worst = 0;
  int compared = 0;
  for (const auto& row : record::readTimeseries(run_dir + "/timeseries.csv")) {
    if (row.uav != 0 || row.guidance != summary["guidance"].begin().key()) continue;
    const auto at = fcd.find(first_ms + std::lround(row.t * 1000));
    if (at == fcd.end()) return INFINITY;
    // fcd gives the front bumper; the timeseries the centre.
    const double heading = M_PI / 2 - at->second.angle_deg * M_PI / 180;
    const double cx = at->second.x - 0.5 * kCarLength * std::cos(heading);
    const double cy = at->second.y - 0.5 * kCarLength * std::sin(heading);
    worst = std::max(worst, std::hypot(cx - row.target_x, cy - row.target_y));
    ++compared;
  }
  EXPECT_GT(compared, 10);
  return worst;
}

constexpr const char* kRun =
    "run --no-progress --guidance lvfg --duration 60 --set control.warmup_s=10 "
    "--set traffic.warmup_s=40 ";

TEST(Replay, BundledNetworkReplaysTheTargetWithinACarLengthForSeveralSeeds) {
  for (int seed : {3, 8}) {
    const std::string out = freshDir("bundled_" + std::to_string(seed));
    const CliResult r =
        runStandoff(std::string(kRun) + "--seed " + std::to_string(seed) + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_LT(worstReplayGap(out), kTolerance) << "seed " << seed;
  }
}

// DIR/sumo/fcd.xml, read by SUMO's own sumolib: the target under its SUMO id with the very
// positions, angles and time labels SUMO's --fcd-output gives the replay, and every UAV of both
// laws at every control step.
TEST(Replay, FcdHoldsTheChaseAsSumoWritesItsOwn) {
  const std::string out = freshDir("fcd_run");
  const CliResult r = runStandoff(
      "run --no-progress --duration 60 --set control.warmup_s=10 --set traffic.warmup_s=40 "
      "--seed 3 --out " +
      out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = readJson(out + "/summary.json");
  const std::string target = summary["target"]["id"];
  const std::string listing = freshDir("fcd_listing") + "/vehicles.txt";
  // One line per vehicle entry: time id x y angle.
  const std::string script =
      "import os, sys\n"
      "sys.path.append(os.path.join(os.environ.get('SUMO_HOME', '/usr/share/sumo'), 'tools'))\n"
      "import sumolib\n"
      "with open(sys.argv[2], 'w') as out:\n"
      "    for step in sumolib.xml.parse(sys.argv[1], 'timestep'):\n"
      "        for v in step.vehicle or []:\n"
      "            out.write(f'{step.time} {v.id} {v.x} {v.y} {v.angle}\\n')\n";
  const std::string script_path = freshDir("fcd_script") + "/list.py";
  { std::ofstream(script_path) << script; }
  const std::string cmd =
      "python3 " + script_path + " " + out + "/sumo/fcd.xml " + listing + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::map<std::string, int> entries;
  std::map<long, FcdPoint> ours;
  std::ifstream in(listing);
  double time = 0;
  std::string id;
  FcdPoint p;
  while (in >> time >> id >> p.x >> p.y >> p.angle_deg) {
    ++entries[id];
    if (id == target) ours[std::lround(time * 1000)] = p;
  }
  const int steps = entries[target];
  EXPECT_GT(steps, 100);  // 60 s at Ts = 0.5
  for (const char* uav : {"nmpc.uav0", "nmpc.uav1", "lvfg.uav0", "lvfg.uav1"})
    EXPECT_EQ(entries[uav], steps) << uav;
  EXPECT_EQ(entries.size(), 5u);
  const auto sumo = replayTarget(out, target);
  int compared = 0;
  for (const auto& [ms, point] : ours) {
    const auto at = sumo.find(ms);
    ASSERT_NE(at, sumo.end()) << "SUMO has no state of the target at " << ms << " ms";
    EXPECT_NEAR(point.x, at->second.x, 0.011) << ms;
    EXPECT_NEAR(point.y, at->second.y, 0.011) << ms;
    EXPECT_NEAR(point.angle_deg, at->second.angle_deg, 0.011) << ms;
    ++compared;
  }
  EXPECT_EQ(compared, steps);
}

TEST(Replay, GeneratedNetworkReplaysTheTargetWithinACarLength) {
  const std::string dir = freshDir("grid");
  const std::string net = dir + "/grid.net.xml";
  ASSERT_EQ(std::system(("netgenerate --grid --grid.number 5 --grid.length 150 -L 2 -o " + net +
                         " >/dev/null 2>&1")
                            .c_str()),
            0);
  const CliResult r = runStandoff(std::string(kRun) + "--seed 5 --net " + net +
                                  " --set traffic.target_min_route_m=500 --set traffic.period_s=2"
                                  " --out " +
                                  dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(worstReplayGap(dir + "/out"), kTolerance);
}

TEST(Replay, RunFolderWithARelativeOutStillReplaysAfterBeingMoved) {
  const std::string dir = freshDir("relative");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const CliResult r = runStandoff(std::string(kRun) + "--seed 4 --out runs/one");
  fs::current_path(cwd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  fs::rename(dir + "/runs", dir + "/moved");
  const std::string config = readFile(dir + "/moved/one/sumo/run.sumocfg");
  EXPECT_EQ(config.find(dir), std::string::npos) << "run-folder files must be relative\n" << config;
  EXPECT_LT(worstReplayGap(dir + "/moved/one"), kTolerance);
}

TEST(Replay, SumocfgRunKeepsTheUsersAdditionalFilesAndTheirVehicleTypes) {
  const std::string dir = freshDir("user");
  ASSERT_EQ(std::system(("netgenerate --grid --grid.number 4 --grid.length 200 -o " + dir +
                         "/grid.net.xml >/dev/null 2>&1")
                            .c_str()),
            0);
  writeFile(dir + "/types.add.xml",
            "<additional><vType id=\"sedan\" length=\"5\" maxSpeed=\"11\" sigma=\"0.5\"/>"
            "</additional>\n");
  std::string routes = "<routes>\n";
  for (int k = 0; k < 12; ++k)
    routes += "  <vehicle id=\"v" + std::to_string(k) + "\" type=\"sedan\" depart=\"" +
              std::to_string(k * 2) +
              "\"><route edges=\"A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2 D2D1\"/></vehicle>\n";
  writeFile(dir + "/user.rou.xml", routes + "</routes>\n");
  writeFile(dir + "/user.sumocfg",
            "<configuration><input><net-file value=\"grid.net.xml\"/>"
            "<route-files value=\"user.rou.xml\"/><additional-files value=\"types.add.xml\"/>"
            "</input></configuration>\n");
  const CliResult r = runStandoff(
      "run --no-progress --guidance lvfg --duration 40 --set control.warmup_s=10 --sumocfg " + dir +
      "/user.sumocfg --target v5 --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(readFile(dir + "/out/sumo/run.sumocfg").find("types.add.xml"), std::string::npos);
  EXPECT_LT(worstReplayGap(dir + "/out"), kTolerance);
}

}  // namespace
}  // namespace standoff::test
