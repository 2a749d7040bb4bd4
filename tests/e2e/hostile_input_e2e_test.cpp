// Hostile values (issue 14): what used to give a plausible wrong answer with exit 0, hang, grow
// without bound or end in "internal error" is now refused with exit 2 and one line naming the
// option, key or file, by `run --check` exactly as by the run itself; or it now works.
#include <sys/stat.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

class HostileInput : public testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("hostile"); }

  std::string file(const std::string& name, const std::string& text) {
    writeFile(dir_ + "/" + name, text);
    return dir_ + "/" + name;
  }

  // A 3x3 grid of 200 m blocks, made by the test itself.
  std::string gridNet() {
    const std::string net = dir_ + "/grid.net.xml";
    const std::string cmd =
        "netgenerate --grid --grid.number 3 --grid.length 200 -o " + net + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return net;
  }

  // A target crossing the grid at 10 m/s for 40 s.
  std::string straightDrive() {
    std::string csv = "t,x,y\n";
    for (int t = 0; t <= 40; t += 2)
      csv += std::to_string(t) + "," + std::to_string(10 * t) + ",200\n";
    return file("drive.csv", csv);
  }

  // Both `run --check` and the run itself refuse `args` with exit 2, naming `mentions`.
  void expectRefusedByCheckAndRun(const std::string& args, const std::string& mentions) {
    for (const char* mode : {" --check", ""}) {
      const std::string out = dir_ + "/out" + (*mode ? "-check" : "-run");
      const std::string duration =
          args.find("--duration") == std::string::npos ? " --duration 20" : "";
      const CliResult r =
          runStandoff("run --no-progress" + duration + " --out " + out + " " + args + mode);
      EXPECT_FALSE(r.signalled) << args << mode;
      EXPECT_EQ(r.exit_code, 2) << args << mode << "\n" << r.err;
      EXPECT_NE(r.err.find(mentions), std::string::npos) << args << mode << "\nstderr: " << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
      EXPECT_FALSE(fs::exists(out + "/summary.json")) << args << mode;
    }
  }

  // A fast real run: the replayed drive on the grid, LVFG only, no SUMO.
  CliResult replayRun(const std::string& out, const std::string& extra) {
    return runStandoff(
        "run --no-progress --guidance lvfg --duration 20 --set control.warmup_s=5 "
        "--trajectory " +
        straightDrive() + " --out " + out + " " + extra);
  }

  std::string dir_;
};

// --- wrong results with exit 0 ---

TEST_F(HostileInput, SumoStepThatSumoWouldRoundIsRefused) {
  expectRefusedByCheckAndRun("--set control.sumo_step_s=0.0005", "control.sumo_step_s");
}

TEST_F(HostileInput, FaultAfterTheRunNeverHappens) {
  const std::string out = dir_ + "/out";
  const CliResult r = replayRun(out, "--set fault.uav=0 --set fault.at_s=1e300");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(out + "/summary.json");
  EXPECT_FALSE(s["guidance"]["lvfg"].contains("fault")) << s["guidance"]["lvfg"].dump();
}

TEST_F(HostileInput, SeedOutsideUnsigned64BitsIsRefusedByRunAndBatch) {
  for (const char* seed : {"-1", "18446744073709551616", "1.5", "0x10", "", "+3"}) {
    expectRefusedByCheckAndRun(std::string("--seed '") + seed + "'", "--seed");
    const CliResult b = runStandoff(std::string("batch --no-progress --runs 1 --seed '") + seed +
                                    "' --out " + dir_ + "/batch");
    EXPECT_EQ(b.exit_code, 2) << seed << "\n" << b.err;
    EXPECT_NE(b.err.find("--seed"), std::string::npos) << b.err;
  }
}

TEST_F(HostileInput, LargestSeedRoundTripsThroughSummaryAndScenario) {
  const std::string out = dir_ + "/out";
  const CliResult r = replayRun(out, "--seed 18446744073709551615");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(out + "/summary.json")["seed"].get<uint64_t>(), 18446744073709551615ULL);
}

TEST_F(HostileInput, QuotedAndBackslashedNameRepeatsTheRun) {
  const std::string first = dir_ + "/first";
  const CliResult a = replayRun(first, "--seed 5 --set 'name=a\"b\\c: #x'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const nlohmann::json s1 = readJson(first + "/summary.json");
  EXPECT_EQ(s1["scenario"], "a\"b\\c: #x");
  const std::string second = dir_ + "/second";
  const CliResult b = replayRun(second, "--seed 5 --config " + first + "/scenario.yaml");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(withoutTiming(readJson(second + "/summary.json")), withoutTiming(s1));
  EXPECT_EQ(readFile(second + "/scenario.yaml"), readFile(first + "/scenario.yaml"));
}

TEST_F(HostileInput, NameThatIsNotUtf8IsRefused) {
  // summary.json must be UTF-8: the run used to end in "internal error" after simulating.
  expectRefusedByCheckAndRun("--set \"$(printf 'name=a\\377b')\"", "'name'");
}

TEST_F(HostileInput, RenderOfALawTheRunDidNotFlyIsRefused) {
  const std::string out = dir_ + "/out";
  const CliResult r = replayRun(out, "--net " + gridNet());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliResult v = runStandoff("render " + out + " --guidance nmpc --out " + dir_ + "/v.mp4");
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_NE(v.err.find("nmpc"), std::string::npos) << v.err;
  EXPECT_NE(v.err.find("lvfg"), std::string::npos) << v.err;  // the laws the run has
  EXPECT_FALSE(fs::exists(dir_ + "/v.mp4"));
}

TEST_F(HostileInput, LagsThatMakeTheTruthIntegrationDivergeAreRefused) {
  expectRefusedByCheckAndRun("--set uav.tau_v=1e-4", "uav.tau_v");
  expectRefusedByCheckAndRun("--set uav.tau_w=1e-4", "uav.tau_w");
}

TEST_F(HostileInput, CoordinatesBeyondDoublePrecisionAreRefused) {
  expectRefusedByCheckAndRun(
      "--trajectory " + file("far.csv", "t,x,y\n0,1e8,0\n1,1.00000001e8,0\n"), "1e7 m");
  const std::string far = dir_ + "/far.net.xml";
  const std::string cmd =
      "netconvert -s " + gridNet() + " --offset.x 2e7 -o " + far + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  expectRefusedByCheckAndRun("--net " + far, "1e7 m");
}

// --- hangs and unbounded resources ---

TEST_F(HostileInput, TrajectoryClockThatCannotAdvanceIsRefused) {
  expectRefusedByCheckAndRun(
      "--trajectory " + file("late.csv", "t,x,y\n1e17,0,0\n1.0000000000000002e17,10,0\n"),
      "late.csv");
}

TEST_F(HostileInput, InputPathsThatAreNotRegularFilesAreRefusedWithoutOpening) {
  const std::string fifo = dir_ + "/input.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string sub = dir_ + "/a_directory";
  fs::create_directories(sub);
  for (const std::string& path : {fifo, sub}) {
    for (const char* option : {"--config", "--net", "--trajectory", "--sumocfg", "--osm"})
      expectRefusedByCheckAndRun(std::string(option) + " " + path, path);
  }
}

TEST_F(HostileInput, VideoWithAnExtremeSpeedIsRefused) {
  expectRefusedByCheckAndRun("--video --speed 1e-9", "speed");
  expectRefusedByCheckAndRun("--video --speed 1e12", "speed");
  expectRefusedByCheckAndRun("--video --duration 1e6", "frames");
  const std::string out = dir_ + "/out";
  ASSERT_EQ(replayRun(out, "--net " + gridNet()).exit_code, 0);
  for (const char* speed : {"1e-9", "1e12"}) {
    const CliResult v =
        runStandoff("render " + out + " --speed " + speed + " --out " + dir_ + "/v.mp4");
    EXPECT_EQ(v.exit_code, 2) << speed << "\n" << v.err;
    EXPECT_NE(v.err.find("speed"), std::string::npos) << v.err;
  }
}

TEST_F(HostileInput, UnboundedSizesAreRefusedBeforeAnythingIsAllocated) {
  expectRefusedByCheckAndRun("--duration 1e15", "--duration");
  expectRefusedByCheckAndRun("--set traffic.period_s=1e-9", "traffic.period_s");
  expectRefusedByCheckAndRun("--set traffic.warmup_s=1e15", "traffic.warmup_s");
  expectRefusedByCheckAndRun("--duration 1e5 --set control.Ts=0.01 --set control.sumo_step_s=0.01",
                             "control steps");
  const CliResult j =
      runStandoff("batch --no-progress --runs 1 --jobs 1000000000 --out " + dir_ + "/batch");
  EXPECT_EQ(j.exit_code, 2) << j.err;
  EXPECT_NE(j.err.find("jobs"), std::string::npos) << j.err;
  const CliResult b = runStandoff("batch --no-progress --runs 2000000000 --out " + dir_ + "/batch");
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("runs"), std::string::npos) << b.err;
  const CliResult d =
      runStandoff("batch --no-progress --runs 1 --duration 1e15 --out " + dir_ + "/batch");
  EXPECT_EQ(d.exit_code, 2) << d.err;
  EXPECT_NE(d.err.find("duration"), std::string::npos) << d.err;
}

// --- wrong exit codes ---

TEST_F(HostileInput, SpeedLimitAtOrAboveTheNominalSpeedIsRefused) {
  expectRefusedByCheckAndRun("--set uav.vmax=40", "uav.vmax");
}

TEST_F(HostileInput, GateProbabilityOfOneIsRefused) {
  expectRefusedByCheckAndRun("--set ekf.gate_probability=1", "ekf.gate_probability");
}

TEST_F(HostileInput, RenderOfASummaryOfAnotherShapeNamesTheFileAndKey) {
  struct Case {
    const char* summary;
    const char* key;
  };
  for (const Case& c : {Case{"{}", "network"}, Case{"[1, 2]", "object"},
                        Case{"{\"network\": {\"path\": 7}}", "network.path"},
                        Case{"{\"network\": {\"path\": \"x\"}, \"guidance\": 3}", "guidance"},
                        Case{"\"text\"", "object"}}) {
    const std::string run = freshDir("run");
    writeFile(run + "/summary.json", c.summary);
    writeFile(run + "/scenario.yaml", "name: other\n");  // so only the summary is wrong
    const CliResult r = runStandoff("render " + run + " --out " + run + "/v.mp4");
    EXPECT_EQ(r.exit_code, 2) << c.summary << "\n" << r.err;
    EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.summary << ": " << r.err;
  }
}

TEST_F(HostileInput, CorruptMiddleLineOfRunsJsonlNamesTheFileAndLine) {
  const std::string out = dir_ + "/batch";
  fs::create_directories(out);
  writeFile(out + "/runs.jsonl",
            "{\"run\":0,\"seed\":1,\"status\":\"failed\"}\n{\"run\":1,\"se\n"
            "{\"run\":2,\"seed\":3,\"status\":\"failed\"}\n");
  const CliResult r = runStandoff("batch --no-progress --runs 3 --duration 20 --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("runs.jsonl:2"), std::string::npos) << r.err;
}

TEST_F(HostileInput, MergeOfABatchJsonOfAnotherShapeNamesTheFile) {
  for (const char* identity : {"[1]", "{\"runs\": \"many\"}", "{\"runs\": 2000000000}"}) {
    const std::string in = freshDir("shard");
    writeFile(in + "/runs.jsonl", "{\"run\":0,\"seed\":1,\"status\":\"failed\"}\n");
    writeFile(in + "/batch.json", identity);
    const CliResult r = runStandoff("merge " + in + " --out " + dir_ + "/merged");
    EXPECT_EQ(r.exit_code, 2) << identity << "\n" << r.err;
    EXPECT_NE(r.err.find("batch.json"), std::string::npos) << r.err;
  }
}

TEST_F(HostileInput, LargestBatchSeedIsRecordedAndResumes) {
  const std::string out = dir_ + "/batch";
  const std::string cmd =
      "batch --no-progress --runs 1 --duration 20 --seed 18446744073709551615 "
      "--guidance lvfg --set traffic.period_s=0 --set control.warmup_s=5 "
      "--out " +
      out;
  const CliResult first = runStandoff(cmd);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(readJson(out + "/batch.json")["seed"].get<uint64_t>(), 18446744073709551615ULL);
  const CliResult again = runStandoff(cmd);  // same batch: resumes, nothing to run
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("1 resumed"), std::string::npos) << again.err;
}

// --- item 7: --set takes YAML flow values ---

TEST_F(HostileInput, SetTakesAYamlListAsInAFile) {
  for (const char* value : {"[3,4]", "'[3, 4]'", "3,4"}) {
    const CliResult c = runStandoff(std::string("run --check --set radar.sigma_r_m=") + value);
    EXPECT_EQ(c.exit_code, 0) << value << "\n" << c.err;
  }
  const std::string out = dir_ + "/out";
  const CliResult r = replayRun(out, "--set radar.sigma_r_m=[3,4] --set uav.hard_limits=true");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(readFile(out + "/scenario.yaml").find("sigma_r_m: [3, 4]"), std::string::npos)
      << readFile(out + "/scenario.yaml");
}

}  // namespace
}  // namespace standoff::test
