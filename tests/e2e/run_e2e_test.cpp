// `standoff run` end to end on the bundled network, with real SUMO (libsumo and TraCI).
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <thread>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

constexpr const char* kShortRun =
    "--duration 90 --set control.warmup_s=30 --set traffic.warmup_s=60";

// One chase shared by several tests (SUMO runs are the slow part of this suite).
const std::string& bundledRun() {
  static const std::string dir = [] {
    const std::string d = freshDir("bundled");
    const CliResult r =
        runStandoff(std::string("run --seed 3 --no-progress ") + kShortRun + " --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

TEST(RunE2E, BothLawsOnTheBundledNetworkWriteTheContractOutputs) {
  const std::string dir = bundledRun();
  const nlohmann::json s = readJson(dir + "/summary.json");
  EXPECT_EQ(s["schema"], "standoff.summary.v1");
  EXPECT_EQ(s["seed"], 3);
  EXPECT_EQ(s["target"]["source"], "libsumo");
  EXPECT_GT(s["network"]["edges"].get<int>(), 100);
  EXPECT_GT(s["target"]["route_length_m"].get<double>(), 100);
  for (const char* law : {"nmpc", "lvfg"}) {
    const auto& m = s["guidance"][law];
    for (const char* key :
         {"mean_standoff_error_m", "rms_standoff_error_m", "mean_phase_error_deg", "uv_consumption",
          "uw_consumption", "min_separation_m", "target_rmse_m", "target_rmse_single_m",
          "limit_violation_frac", "solve_us_mean", "solve_us_p99", "steps", "max_standoff_error_m",
          "p99_standoff_error_m", "prediction_rmse_m", "target_nees"})
      EXPECT_TRUE(m.contains(key)) << law << "." << key;
    for (const char* horizon : {"2", "4", "8"})
      EXPECT_TRUE(m["prediction_rmse_m"][horizon].is_number()) << law << " " << horizon;
    EXPECT_GE(m["max_standoff_error_m"].get<double>(), m["p99_standoff_error_m"].get<double>());
    EXPECT_GT(m["steps"].get<int>(), 100);
    EXPECT_GT(m["min_separation_m"].get<double>(), 30.0) << law;
    EXPECT_EQ(m["target_rmse_single_m"].size(), 2u);
  }
  // Hard limits: the NMPC plan lies inside the box, so its commands never break the limits.
  EXPECT_EQ(s["guidance"]["nmpc"]["limit_violation_frac"].get<double>(), 0.0);
  // The parts are disjoint spans of the run, so they add up to no more than its total.
  double parts = 0;
  for (const char* key :
       {"startup", "traffic", "estimation", "guidance", "recording", "render", "total"}) {
    ASSERT_TRUE(s["timing_s"].contains(key)) << key;
    EXPECT_GE(s["timing_s"][key].get<double>(), 0.0) << key;
    if (std::string(key) != "total") parts += s["timing_s"][key].get<double>();
  }
  EXPECT_GT(s["timing_s"]["startup"].get<double>(), 0.0);
  EXPECT_GT(s["timing_s"]["recording"].get<double>(), 0.0);
  EXPECT_LE(parts, s["timing_s"]["total"].get<double>() + 1e-3);

  const auto rows = record::readTimeseries(dir + "/timeseries.csv");
  EXPECT_EQ(rows.size(),
            2u * 2u * static_cast<size_t>(s["guidance"]["nmpc"]["steps"].get<int>() + 60));
  EXPECT_EQ(readFile(dir + "/timeseries.csv").substr(0, record::timeseriesHeader().size()),
            record::timeseriesHeader());
  EXPECT_TRUE(fs::exists(dir + "/scenario.yaml"));
  EXPECT_TRUE(fs::exists(dir + "/sumo/run.sumocfg"));
  EXPECT_TRUE(fs::exists(dir + "/sumo/background.rou.xml"));
}

TEST(RunE2E, FlownCommandsStayInsideTheHardLimits) {
  const auto rows = record::readTimeseries(bundledRun() + "/timeseries.csv");
  for (const auto& r : rows) {
    ASSERT_LE(std::fabs(r.u_v - 40.0), 10.0 + 1e-9) << r.guidance << " t=" << r.t;
    ASSERT_LE(std::fabs(r.u_omega), 0.2 + 1e-9) << r.guidance << " t=" << r.t;
  }
}

TEST(RunE2E, ReplayConfigRunsInPlainSumo) {
  // As a user runs it (no SUMO_HOME: Debian's sumo does not set one), and it must really
  // simulate up to the configuration's end time, not merely exit with status 0.
  const std::string cfg = bundledRun() + "/sumo/run.sumocfg";
  const std::string steps = freshDir("replay") + "/summary.xml";
  const int status = std::system(
      ("env -u SUMO_HOME sumo -c " + cfg + " --summary-output " + steps + " >/dev/null 2>&1")
          .c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(steps);
  std::string line, last_time;
  while (std::getline(in, line)) {
    const size_t at = line.find("<step time=\"");
    if (at != std::string::npos)
      last_time = line.substr(at + 12, line.find('"', at + 12) - at - 12);
  }
  ASSERT_FALSE(last_time.empty()) << "plain sumo simulated nothing";
  std::ifstream config(cfg);
  const std::string text((std::istreambuf_iterator<char>(config)),
                         std::istreambuf_iterator<char>());
  const size_t end_at = text.find("<end value=\"");
  ASSERT_NE(end_at, std::string::npos);
  const double end_time = std::stod(text.substr(end_at + 12));
  EXPECT_GE(std::stod(last_time), end_time - 1.0);
}

TEST(RunE2E, SameSeedGivesIdenticalSummaryAndConfigRepeatsTheRun) {
  const std::string a = bundledRun();
  const std::string b = freshDir("again");
  ASSERT_EQ(
      runStandoff(std::string("run --seed 3 --no-progress ") + kShortRun + " --out " + b).exit_code,
      0);
  EXPECT_EQ(withoutTiming(readJson(a + "/summary.json")),
            withoutTiming(readJson(b + "/summary.json")));
  const std::string c = freshDir("config");
  const CliResult r = runStandoff("run --seed 3 --no-progress --duration 90 --config " + a +
                                  "/scenario.yaml --out " + c);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(withoutTiming(readJson(a + "/summary.json")),
            withoutTiming(readJson(c + "/summary.json")));
}

TEST(RunE2E, DifferentSeedGivesADifferentDrive) {
  const std::string d = freshDir("seed4");
  ASSERT_EQ(runStandoff(std::string("run --seed 4 --no-progress --guidance lvfg ") + kShortRun +
                        " --out " + d)
                .exit_code,
            0);
  EXPECT_NE(readJson(d + "/summary.json")["target"]["route_length_m"],
            readJson(bundledRun() + "/summary.json")["target"]["route_length_m"]);
}

// The target truth recorded by the bundled SUMO run, as a trajectory CSV (t,x,y) in dir.
std::string recordedDrive(const std::string& dir) {
  const auto rows = record::readTimeseries(bundledRun() + "/timeseries.csv");
  std::string csv = "t,x,y\n";
  for (const auto& r : rows)
    if (r.guidance == "nmpc" && r.uav == 0)
      csv += record::formatShortest(r.t) + "," + record::formatShortest(r.target_x) + "," +
             record::formatShortest(r.target_y) + "\n";
  writeFile(dir + "/drive.csv", csv);
  return dir + "/drive.csv";
}

TEST(RunE2E, TrajectoryReplayTracksTheRecordedTarget) {
  // Replay the target truth recorded by the SUMO run.
  const std::string d = freshDir("trajectory");
  recordedDrive(d);
  const CliResult r =
      runStandoff("run --no-progress --duration 80 --set control.warmup_s=30 --trajectory " + d +
                  "/drive.csv --out " + d + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(d + "/out/summary.json");
  EXPECT_EQ(s["target"]["source"], "trajectory");
  EXPECT_GT(s["guidance"]["nmpc"]["steps"].get<int>(), 50);
  EXPECT_LT(s["guidance"]["nmpc"]["target_rmse_m"].get<double>(), 50);
}

TEST(RunE2E, ABatchReplaysOneTrajectoryUnderEachRunsOwnNoise) {
  const std::string d = freshDir("batch_trajectory");
  recordedDrive(d);
  const CliResult r = runStandoff(
      "batch --runs 2 --duration 60 --guidance nmpc --no-progress "
      "--set control.warmup_s=20 --trajectory " +
      d + "/drive.csv --out " + d + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream log(d + "/out/runs.jsonl");
  std::vector<nlohmann::json> runs;
  for (std::string line; std::getline(log, line);) runs.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(runs.size(), 2u);
  for (const auto& run : runs) {
    EXPECT_EQ(run["status"], "ok");
    EXPECT_EQ(run["target"]["source"], "trajectory");
  }
  // The same drive, different radar noise.
  EXPECT_EQ(runs[0]["target"]["route_length_m"], runs[1]["target"]["route_length_m"]);
  EXPECT_NE(runs[0]["guidance"]["nmpc"]["target_rmse_m"],
            runs[1]["guidance"]["nmpc"]["target_rmse_m"]);
}

TEST(RunE2E, SumocfgWithTargetFollowsTheUsersVehicle) {
  const std::string d = freshDir("sumocfg");
  const std::string run = bundledRun();
  writeFile(d + "/user.sumocfg",
            "<configuration><input><net-file value=\"" +
                readJson(run + "/summary.json")["network"]["path"].get<std::string>() +
                "\"/><route-files value=\"" + run +
                "/sumo/background.rou.xml\"/></input></configuration>\n");
  const CliResult r = runStandoff(
      "run --no-progress --guidance nmpc --duration 60 --set control.warmup_s=10 --sumocfg " + d +
      "/user.sumocfg --target bg3 --out " + d + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(d + "/out/summary.json");
  EXPECT_EQ(s["target"]["id"], "bg3");
  EXPECT_FALSE(s["guidance"].contains("lvfg"));
}

TEST(RunE2E, LossOfAUavIsReportedAndRecorded) {
  const std::string d = freshDir("fault");
  const CliResult r =
      runStandoff(std::string("run --seed 3 --no-progress --uavs 3 --set fault.uav=1 "
                              "--set fault.at_s=45 ") +
                  kShortRun + " --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(d + "/summary.json");
  for (const char* law : {"nmpc", "lvfg"}) {
    const auto& m = s["guidance"][law];
    EXPECT_TRUE(m.contains("mean_standoff_error_m")) << law;  // the contract's keys stay
    ASSERT_TRUE(m.contains("fault")) << law;
    const auto& f = m["fault"];
    EXPECT_EQ(f["uav"], 1);
    EXPECT_NEAR(f["at_s"].get<double>(), 45, 1e-6);
    EXPECT_EQ(f["survivors"], 2);
    for (const char* window : {"before", "after"})
      for (const char* key : {"mean_standoff_error_m", "mean_phase_error_deg", "steps"})
        EXPECT_TRUE(f[window].contains(key)) << law << "." << window << "." << key;
    EXPECT_NEAR(f["detected_s"].get<double>(), 6 * 0.5, 1e-9);  // the default timeout
    EXPECT_TRUE(f.contains("respace_time_s"));
  }
  // The lost UAV's rows stay in the recording, flagged and frozen where it was lost.
  const auto rows = record::readTimeseries(d + "/timeseries.csv");
  std::optional<record::TimeseriesRow> at_loss;
  for (const auto& row : rows) {
    if (row.guidance != "nmpc" || row.uav != 1) continue;
    EXPECT_EQ(row.lost, row.t >= 45 - 1e-6) << row.t;
    if (!row.lost) {
      EXPECT_EQ(row.team_n, 3) << row.t;
      continue;
    }
    if (!at_loss) at_loss = row;
    EXPECT_EQ(row.x, at_loss->x);
    EXPECT_EQ(row.y, at_loss->y);
  }
  EXPECT_TRUE(at_loss);
}

TEST(RunE2E, AttachesToASumoServerThroughTraci) {
  const std::string run = bundledRun();
  const int port = freeLoopbackPort();
  const pid_t server = ::fork();
  if (server == 0) {
    const std::string p = std::to_string(port);
    const std::string cfg = run + "/sumo/run.sumocfg";
    ::execlp("sumo", "sumo", "-c", cfg.c_str(), "--remote-port", p.c_str(), "--num-clients", "1",
             "--step-length", "0.1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::string d = freshDir("traci");
  const CliResult r = runStandoff(
      "run --no-progress --guidance lvfg --duration 40 --set control.warmup_s=10 "
      "--set traffic.warmup_s=20 --traci 127.0.0.1:" +
      std::to_string(port) + " --out " + d);
  int status = 0;
  ::kill(server, SIGTERM);
  ::waitpid(server, &status, 0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(d + "/summary.json")["target"]["source"], "traci");
}

}  // namespace
}  // namespace standoff::test
