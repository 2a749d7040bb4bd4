// What a red-team pass over the issue-14 fixes found: inputs that still gave a plausible run with
// exit 0 although part of what the user wrote was dropped, or that a user's ordinary tools write
// and standoff refused. Each case runs the real binary on files the test writes itself.
#include <filesystem>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

class RedTeam : public testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("redteam"); }

  std::string file(const std::string& name, const std::string& text) {
    writeFile(dir_ + "/" + name, text);
    return dir_ + "/" + name;
  }

  // A target crossing 400 m at 10 m/s: a run without SUMO, a few seconds long.
  std::string straightDrive(const std::string& prefix = "") {
    std::string csv = prefix + "t,x,y\n";
    for (int t = 0; t <= 40; t += 2)
      csv += std::to_string(t) + "," + std::to_string(10 * t) + ",200\n";
    return file("drive.csv", csv);
  }

  static std::string replayArgs(const std::string& trajectory, const std::string& out) {
    return "run --no-progress --guidance lvfg --duration 10 --set control.warmup_s=1"
           " --trajectory " +
           trajectory + " --out " + out;
  }
  CliResult replay(const std::string& trajectory, const std::string& out,
                   const std::string& extra = "") {
    return runStandoff(replayArgs(trajectory, out) + " " + extra);
  }

  // `run --check` and the run refuse the scenario with exit 2 and one line naming `mentions`,
  // and the run leaves no summary.
  void expectScenarioRefused(const std::string& yaml, const std::string& mentions) {
    const std::string config = file("scenario.yaml", yaml);
    const std::string drive = straightDrive();
    for (const char* mode : {" --check", ""}) {
      const std::string out = dir_ + "/out" + (*mode ? "-check" : "-run");
      const CliResult r = replay(drive, out, "--config " + config + mode);
      EXPECT_FALSE(r.signalled) << mode;
      EXPECT_EQ(r.exit_code, 2) << mode << "\n" << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find(mentions), std::string::npos) << mode << "\nstderr: " << r.err;
      EXPECT_FALSE(fs::exists(out + "/summary.json")) << mode;
    }
  }

  std::string dir_;
};

// YAML forbids a repeated key; yaml-cpp keeps both and the later value used to win silently.
TEST_F(RedTeam, ScenarioKeyGivenTwiceIsRefused) {
  expectScenarioRefused("control:\n  Ts: 0.5\n  Ts: 1\n", "'control.Ts' is given twice");
}

TEST_F(RedTeam, ScenarioSectionGivenTwiceIsRefused) {
  expectScenarioRefused("control:\n  Ts: 0.5\ncontrol:\n  Ts: 1\n", "'control' is given twice");
}

TEST_F(RedTeam, ScenarioKeyGivenDottedAndNestedIsRefused) {
  expectScenarioRefused("control:\n  Ts: 0.5\ncontrol.Ts: 1\n", "'control.Ts' is given twice");
}

// Only the first document was read: the second one's values were dropped without a word.
TEST_F(RedTeam, ScenarioOfTwoYamlDocumentsIsRefused) {
  expectScenarioRefused("control:\n  Ts: 0.5\n---\ncontrol:\n  Ts: 1\n", "2 YAML documents");
}

TEST_F(RedTeam, ScenarioWithAStrayTrailingDocumentSeparatorIsAccepted) {
  const std::string config = file("scenario.yaml", "control:\n  Ts: 0.5\n---\n");
  const CliResult r = replay(straightDrive(), dir_ + "/out", "--check --config " + config);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Spreadsheet programs save CSV with a UTF-8 byte-order mark; it used to make the header
// "not start with t,x,y". The run must be the same as without the mark.
TEST_F(RedTeam, TrajectoryWithAByteOrderMarkIsRead) {
  const CliResult plain = replay(straightDrive(), dir_ + "/plain");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const CliResult bom = replay(straightDrive("\xEF\xBB\xBF"), dir_ + "/bom");
  ASSERT_EQ(bom.exit_code, 0) << bom.err;
  EXPECT_EQ(withoutTiming(readJson(dir_ + "/bom/summary.json")),
            withoutTiming(readJson(dir_ + "/plain/summary.json")));
}

// The UAVs' states of every row (guidance,t,uav,x,y,psi,v,omega): the run's outcome without the
// wall-clock columns.
std::string flownStates(const std::string& timeseries) {
  std::istringstream in(readFile(timeseries));
  std::string line, states;
  while (std::getline(in, line)) {
    size_t at = 0;
    for (int field = 0; field < 8 && at != std::string::npos; ++field) at = line.find(',', at + 1);
    states += line.substr(0, at) + "\n";
  }
  return states;
}

// Runs finishing at once into one --out used to interleave their publishing: one failed with
// exit 4 ("Directory not empty") and DIR could hold one run's summary beside another's records.
TEST_F(RedTeam, ConcurrentRunsIntoOneOutputFolderLeaveOneWholeRun) {
  // Embedded SUMO on a small grid without background traffic: runs of about a second, so that
  // their commits overlap.
  const std::string net = dir_ + "/grid.net.xml";
  ASSERT_EQ(std::system(("netgenerate --grid --grid.number 4 --grid.length 200 -o " + net +
                         " >/dev/null 2>&1")
                            .c_str()),
            0);
  const auto args = [&](const std::string& out) {
    return "run --no-progress --guidance lvfg --duration 10 --set control.warmup_s=5"
           " --set traffic.warmup_s=5 --set traffic.target_min_route_m=300"
           " --set traffic.period_s=0 --net " +
           net + " --out " + out;
  };
  const std::string shared = dir_ + "/shared";
  for (int round = 0; round < 3; ++round) {
    // All six started at once by one shell, each recording its exit status (the harness's
    // runStandoff shares one stderr file and cannot run concurrently).
    std::string script;
    for (int seed = 1; seed <= 6; ++seed) {
      const std::string rc = dir_ + "/rc" + std::to_string(seed);
      script += "(" + std::string(STANDOFF_BINARY) + " " + args(shared) + " --seed " +
                std::to_string(seed) + " >/dev/null 2>" + rc + ".err; echo $? >" + rc + ") & ";
    }
    ASSERT_EQ(std::system((script + "wait").c_str()), 0);
    for (int seed = 1; seed <= 6; ++seed) {
      const std::string rc = dir_ + "/rc" + std::to_string(seed);
      EXPECT_EQ(readFile(rc), "0\n") << readFile(rc + ".err");
    }
    const int seed = readJson(shared + "/summary.json")["seed"].get<int>();
    const std::string solo = dir_ + "/solo-" + std::to_string(seed);
    if (!fs::exists(solo)) {
      ASSERT_EQ(runStandoff(args(solo) + " --seed " + std::to_string(seed)).exit_code, 0);
    }
    EXPECT_EQ(flownStates(shared + "/timeseries.csv"), flownStates(solo + "/timeseries.csv"))
        << "summary.json of seed " << seed << " beside another run's timeseries.csv";
    EXPECT_EQ(readFile(shared + "/scenario.yaml"), readFile(solo + "/scenario.yaml"));
    for (const auto& entry : fs::directory_iterator(shared)) {
      EXPECT_EQ(entry.path().filename().string().rfind(".standoff-staging-", 0), std::string::npos)
          << entry.path();
    }
  }
}

}  // namespace
}  // namespace standoff::test

namespace standoff::test {
namespace {

TEST(RedTeamRender, RecordingWithNonFinitePositionsIsRefused) {
  const std::string dir = freshDir("render_nan");
  std::string csv = "t,x,y\n";
  for (int t = 0; t <= 20; t += 2)
    csv += std::to_string(t) + "," + std::to_string(1000 + 10 * t) + ",1500\n";
  writeFile(dir + "/drive.csv", csv);
  const std::string out = dir + "/run";
  ASSERT_EQ(runStandoff("run --no-progress --guidance lvfg --duration 10 --trajectory " + dir +
                        "/drive.csv --net " + std::string(STANDOFF_SOURCE_DIR) +
                        "/sumo_net/default/urban.net.xml.gz --out " + out)
                .exit_code,
            0);
  // Replace the x of the third data row by nan, as a diverged or edited recording would hold.
  std::string series = readFile(out + "/timeseries.csv");
  size_t line = 0;
  for (int k = 0; k < 3; ++k) line = series.find('\n', line) + 1;
  const size_t x_begin = [&] {
    size_t p = line;
    for (int c = 0; c < 3; ++c) p = series.find(',', p) + 1;
    return p;
  }();
  series.replace(x_begin, series.find(',', x_begin) - x_begin, "nan");
  writeFile(out + "/timeseries.csv", series);
  const CliResult r = runStandoff("render " + out + " --size 320x240 --out " + dir + "/v.mp4");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("data row 3"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/v.mp4"));
}

}  // namespace
}  // namespace standoff::test
