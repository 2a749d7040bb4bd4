// SUMO's command-line habits: its short and long names for the network and the configuration,
// a suggestion for a mistyped option or command, the shipped scenarios by name, and a batch's
// default output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {

namespace fs = std::filesystem;

std::string gridNetwork(const std::string& dir) {
  const std::string net = dir + "/grid.net.xml";
  const std::string cmd =
      "netgenerate --grid --grid.number 4 --grid.length 200 -o " + net + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return net;
}

TEST(CliHabits, SumosNamesForTheNetworkAndTheConfigurationWork) {
  const std::string dir = freshDir("cli_names");
  const std::string net = gridNetwork(dir);
  for (const char* name : {"-n", "--net-file", "--net"}) {
    const CliResult r = runStandoff(std::string("run --check ") + name + " " + net +
                                    " --set traffic.target_min_route_m=300 --out " + dir + "/o");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
  // The configuration's names reach the same option: a missing file is refused as --sumocfg.
  for (const char* name : {"-c", "--configuration-file"}) {
    const CliResult r = runStandoff(std::string("run --check ") + name + " " + dir +
                                    "/missing.sumocfg --out " + dir + "/o");
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_NE(r.err.find("--sumocfg"), std::string::npos) << r.err;
  }
}

TEST(CliHabits, AMistypedOptionOrCommandGetsTheOneItMeant) {
  CliResult r = runStandoff("run --duraton 30 --out " + freshDir("cli_typo") + "/o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean --duration?"), std::string::npos) << r.err;
  r = runStandoff("batch --runs 2 --jbos 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean --jobs?"), std::string::npos) << r.err;
  r = runStandoff("bacth --runs 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean batch?"), std::string::npos) << r.err;
  // Nothing near: no guess.
  r = runStandoff("run --zzzzzzzz 3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
}

TEST(CliHabits, ShippedScenariosAreTakenByName) {
  const std::string dir = freshDir("cli_config");
  CliResult r = runStandoff(
      "run --config paper --duration 20 --no-progress --guidance lvfg --out " + dir + "/paper");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The effective scenario is config/paper.yaml's: its name and its tracker.
  const nlohmann::json summary = readJson(dir + "/paper/summary.json");
  EXPECT_EQ(summary["scenario"], "paper");
  EXPECT_EQ(summary["tracking_model"], "singer");
  r = runStandoff("run --check --config papr --out " + dir + "/o");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--config papr"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("shipped: default, paper"), std::string::npos) << r.err;
}

TEST(CliHabits, ABatchWithoutOutWritesOutBatchSeed) {
  const std::string dir = freshDir("cli_batch_out");
  const CliResult r =
      runStandoff("batch --runs 1 --duration 10 --seed 9 --no-progress", "cd " + dir + " && ");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/batch-9/runs.jsonl"));
  EXPECT_TRUE(fs::exists(dir + "/out/batch-9/report.md"));
}

}  // namespace
}  // namespace standoff::test
