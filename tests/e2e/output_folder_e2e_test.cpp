// The output-folder discipline (docs/contract.md, "Output folder"): a refused, failed or
// interrupted run leaves DIR as it found it; a finished run leaves only its own outputs; output
// paths that are not files, or that are the run's own outputs, are refused before anything runs.
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

// A quick run: a recorded straight drive over the bundled network (no SUMO start-up).
std::string quickDrive(const std::string& dir, int duration_s = 30) {
  std::string csv = "t,x,y\n";
  for (int i = 0; i <= 40; ++i)
    csv += std::to_string(i) + "," + std::to_string(1000 + 10 * i) + ",1500\n";
  writeFile(dir + "/drive.csv", csv);
  return "run --trajectory " + dir + "/drive.csv --net " + std::string(STANDOFF_SOURCE_DIR) +
         "/sumo_net/default/urban.net.xml.gz --duration " + std::to_string(duration_s) +
         " --set control.warmup_s=5 --no-progress";
}

bool hasStaging(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(".standoff-staging-", 0) == 0) return true;
  return false;
}

class OutputFolder : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("out");
    out_ = dir_ + "/run";
  }
  std::string dir_, out_;
};

TEST_F(OutputFolder, RefusedLateRunLeavesTheEarlierResultUntouched) {
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  const std::string summary = readFile(out_ + "/summary.json");
  const std::string scenario = readFile(out_ + "/scenario.yaml");
  // Refused only once SUMO runs: the followed vehicle never departs.
  const CliResult r = runStandoff(
      "run --target no_such_car --set traffic.period_s=0 --duration 20 "
      "--no-progress --set name=other --out " +
      out_);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(readFile(out_ + "/summary.json"), summary);
  EXPECT_EQ(readFile(out_ + "/scenario.yaml"), scenario);
  EXPECT_FALSE(hasStaging(out_));
}

TEST_F(OutputFolder, ReusedFolderKeepsNoStaleOutputsOfAnEarlierRun) {
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --video --size 320x240 --out " + out_).exit_code, 0);
  ASSERT_TRUE(fs::exists(out_ + "/chase.mp4"));
  writeFile(out_ + "/notes.txt", "the user's own file");
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  EXPECT_FALSE(fs::exists(out_ + "/chase.mp4")) << "a video of the earlier run beside this summary";
  EXPECT_TRUE(fs::exists(out_ + "/summary.json"));
  EXPECT_EQ(readFile(out_ + "/notes.txt"), "the user's own file");  // not ours: kept
  EXPECT_FALSE(hasStaging(out_));
}

TEST_F(OutputFolder, VideoPathsThatAreNotVideoFilesAreRefusedBeforeSimulating) {
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  const std::string csv = readFile(out_ + "/timeseries.csv");
  fs::create_directories(dir_ + "/a_folder.mp4");
  for (const std::string& bad :
       {out_ + "/timeseries.csv", std::string("/dev/null"), dir_ + "/a_folder.mp4",
        dir_ + "/video.txt", out_ + "/sumo/chase.mp4", out_ + "/figures/x.mp4"}) {
    const CliResult r = runStandoff(quickDrive(dir_) + " --out " + out_ + " --video " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find("--video"), std::string::npos) << r.err;
  }
  EXPECT_EQ(readFile(out_ + "/timeseries.csv"), csv);
  EXPECT_TRUE(fs::is_directory(dir_ + "/a_folder.mp4"));
}

TEST_F(OutputFolder, RenderNeverOverwritesTheRunsRecordings) {
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  const std::string csv = readFile(out_ + "/timeseries.csv");
  for (const std::string& bad :
       {out_ + "/timeseries.csv", std::string("/dev/null"), out_ + "/sumo/x.mp4"}) {
    const CliResult r = runStandoff("render " + out_ + " --size 320x240 --out " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  }
  EXPECT_EQ(readFile(out_ + "/timeseries.csv"), csv);
}

TEST_F(OutputFolder, VideoOutsideTheFolderIsPublishedWithTheRun) {
  const std::string video = dir_ + "/elsewhere/chase-7.mp4";
  const CliResult r =
      runStandoff(quickDrive(dir_) + " --size 320x240 --out " + out_ + " --video " + video);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(video), 1000u);
  EXPECT_FALSE(fs::exists(out_ + "/chase.mp4"));
  for (const auto& entry : fs::directory_iterator(dir_ + "/elsewhere"))  // no temporary is left
    EXPECT_EQ(entry.path().filename().string(), "chase-7.mp4");
}

TEST_F(OutputFolder, OutputFolderThatCannotBeCreatedIsBadInput) {
  writeFile(dir_ + "/a_file", "x");
  const CliResult r = runStandoff(quickDrive(dir_) + " --out " + dir_ + "/a_file/run");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  const CliResult f =
      runStandoff(quickDrive(dir_) + " --check --video --frames " + dir_ + "/a_file --out " + out_);
  EXPECT_EQ(f.exit_code, 2) << f.err;
  EXPECT_NE(f.err.find("--frames"), std::string::npos) << f.err;
}

TEST_F(OutputFolder, CheckCreatesNothing) {
  const CliResult r = runStandoff(quickDrive(dir_) + " --check --video --out " + out_ + "/deep");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(OutputFolder, InterruptedRunExits130AndLeavesTheFolderAsItWas) {
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  const std::string summary = readFile(out_ + "/summary.json");
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string cmd = std::string(STANDOFF_BINARY) +
                            " run --duration 3000 --no-progress --set name=long --out " + out_ +
                            " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the run is simulating (its staging folder exists), then ask it to stop.
  for (int i = 0; i < 600 && !hasStaging(out_); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(hasStaging(out_));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(readFile(out_ + "/summary.json"), summary);
  EXPECT_FALSE(hasStaging(out_));
}

TEST_F(OutputFolder, LeftoversOfAKilledRunAreRemovedByTheNextRun) {
  fs::create_directories(out_ + "/.standoff-staging-999999999/sumo");  // no such process
  writeFile(out_ + "/.standoff-staging-999999999/timeseries.csv", "half");
  ASSERT_EQ(runStandoff(quickDrive(dir_) + " --out " + out_).exit_code, 0);
  EXPECT_FALSE(hasStaging(out_));
}

TEST_F(OutputFolder, FullDiskIsExit4AndLeavesNoPartialOutputs) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  const std::string mnt = dir_ + "/small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here";
  const CliResult r = runStandoff(quickDrive(dir_, 40) + " --out " + mnt + "/run");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(r.signalled);
  EXPECT_FALSE(fs::exists(mnt + "/run/summary.json"));
  EXPECT_FALSE(hasStaging(mnt + "/run"));
  ::umount(mnt.c_str());
}

TEST_F(OutputFolder, MetricsThatDoNotExistAreNull) {
  // Shorter than the warm-up: no step counts, so the errors do not exist (null, not 0).
  const CliResult r =
      runStandoff(quickDrive(dir_, 10) + " --set control.warmup_s=60 --out " + out_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(out_ + "/summary.json");
  for (const auto& [law, m] : s["guidance"].items()) {
    EXPECT_TRUE(m["mean_standoff_error_m"].is_null()) << law;
    EXPECT_TRUE(m["mean_phase_error_deg"].is_null()) << law;
    EXPECT_TRUE(m["uv_consumption"].is_null()) << law;
    EXPECT_TRUE(m["target_rmse_m"].is_null()) << law;
    EXPECT_TRUE(m["max_standoff_error_m"].is_null()) << law;
    EXPECT_TRUE(m["p99_standoff_error_m"].is_null()) << law;
    EXPECT_TRUE(m["target_nees"].is_null()) << law;
    for (const char* horizon : {"2", "4", "8"})
      EXPECT_TRUE(m["prediction_rmse_m"][horizon].is_null()) << law << " " << horizon;
    EXPECT_EQ(m["steps"], 0) << law;
    EXPECT_TRUE(m["min_separation_m"].is_number()) << law;
  }
  EXPECT_NE(r.err.find("n/a"), std::string::npos) << r.err;
}

TEST_F(OutputFolder, DivergedIntegrationIsNeverAnOkRun) {
  // A lag far below the integration step makes RK4 blow up: refused, or failed; never exit 0.
  const CliResult r = runStandoff(quickDrive(dir_) + " --set uav.tau_v=0.0001 --out " + out_);
  EXPECT_TRUE(r.exit_code == 2 || r.exit_code == 3) << r.exit_code << " " << r.err;
  EXPECT_FALSE(fs::exists(out_ + "/summary.json"));
}

}  // namespace
}  // namespace standoff::test
