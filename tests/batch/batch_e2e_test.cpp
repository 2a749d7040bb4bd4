// End-to-end tests of `standoff batch` and `standoff merge` on real SUMO: small batches of short
// chases (4 runs of 40 simulated seconds), compared with one reference batch.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "batch/batch_cli.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

constexpr int kRuns = 4;

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Polls (without a wall-clock verdict: the test only fails if the condition never comes true
// before ctest's own timeout).
template <typename Condition>
void waitUntil(Condition condition) {
  while (!condition()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

class BatchE2e : public testing::Test {
 protected:
  // One unsharded, uninterrupted batch with 2 workers: the reference every test compares with.
  static void SetUpTestSuite() {
    reference_ = new std::string(freshTestDir("reference"));
    const BatchCliResult r =
        runStandoffCli(with(smallBatchArgs(*reference_, kRuns), {"--jobs", "2"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }
  static std::string ref(const std::string& file) { return *reference_ + "/" + file; }
  static void expectSameAsReference(const std::string& dir) {
    EXPECT_EQ(deterministicRecords(dir + "/runs.jsonl"), deterministicRecords(ref("runs.jsonl")));
    EXPECT_EQ(deterministicReport(dir + "/report.json").dump(2),
              deterministicReport(ref("report.json")).dump(2));
  }
  static std::string* reference_;
};
std::string* BatchE2e::reference_ = nullptr;

TEST_F(BatchE2e, ReferenceBatchRecordsEveryRunAndWritesTheReport) {
  EXPECT_EQ(completeLines(ref("runs.jsonl")), kRuns);
  const nlohmann::json report = nlohmann::json::parse(readText(ref("report.json")));
  EXPECT_EQ(report["runs"]["ok"], kRuns);
  EXPECT_EQ(report["runs"]["failed"], 0);
  EXPECT_EQ(report["metrics"]["mean_standoff_error_m"]["nmpc"]["n"], kRuns);
  EXPECT_EQ(report["metrics"]["mean_standoff_error_m"]["nmpc_minus_lvfg"]["n"], kRuns);
  EXPECT_TRUE(fs::exists(ref("report.md")));
  for (int i = 0; i < kRuns; ++i)
    EXPECT_TRUE(fs::exists(ref("runs/run-" + std::to_string(i) + "/summary.json"))) << i;
}

TEST_F(BatchE2e, RunsHaveDistinctSeedsFromTheBatchSeed) {
  const auto records = deterministicRecords(ref("runs.jsonl"));
  ASSERT_EQ(records.size(), static_cast<size_t>(kRuns));
  for (size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i]["run"], static_cast<int>(i));
    for (size_t j = 0; j < i; ++j) EXPECT_NE(records[i]["seed"], records[j]["seed"]);
  }
}

TEST_F(BatchE2e, OneWorkerGivesTheSameResultsAsTwo) {
  const std::string dir = freshTestDir("jobs1");
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "1"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectSameAsReference(dir);
}

TEST_F(BatchE2e, MergedShardsEqualTheUnshardedBatch) {
  const std::string dir = freshTestDir("shards");
  for (const char* shard : {"0/2", "1/2"}) {
    const BatchCliResult r =
        runStandoffCli(with(smallBatchArgs(dir + "/shard-" + std::string(1, shard[0]), kRuns),
                            {"--jobs", "2", "--shard", shard}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(completeLines(dir + "/shard-0/runs.jsonl"), 2);
  const BatchCliResult m =
      runStandoffCli({"merge", dir + "/shard-0", dir + "/shard-1", "--out", dir + "/merged"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  expectSameAsReference(dir + "/merged");
}

TEST_F(BatchE2e, MergeDropsDuplicateRuns) {
  const std::string dir = freshTestDir("dup");
  const BatchCliResult m = runStandoffCli(
      {"merge", *reference_, *reference_ + "/../" + fs::path(*reference_).filename().string(),
       "--out", dir + "/merged"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.err.find(std::to_string(kRuns) + " duplicates"), std::string::npos) << m.err;
  expectSameAsReference(dir + "/merged");
}

TEST_F(BatchE2e, ResumeAfterSigkillEqualsAnUninterruptedBatch) {
  const std::string dir = freshTestDir("killed");
  common::Subprocess batch = startStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "1"}),
                                              dir + "/../killed_stderr.txt");
  waitUntil([&] { return completeLines(dir + "/runs.jsonl") >= 1; });
  batch.kill();
  EXPECT_EQ(waitForExit(batch), 128 + SIGKILL);
  const int recorded = completeLines(dir + "/runs.jsonl");
  EXPECT_LT(recorded, kRuns) << "the kill came too late to test a resume";
  // Every line present is whole (ends in a newline and parses).
  const std::string text = readText(dir + "/runs.jsonl");
  EXPECT_TRUE(text.empty() || text.back() == '\n');
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "1"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(recorded) + " resumed"), std::string::npos) << r.err;
  EXPECT_EQ(completeLines(dir + "/runs.jsonl"), kRuns);
  expectSameAsReference(dir);
}

TEST_F(BatchE2e, ResumeDiscardsATornLastLine) {
  const std::string dir = freshTestDir("torn");
  fs::copy_file(ref("batch.json"), dir + "/batch.json");
  const std::string full = readText(ref("runs.jsonl"));
  // Keep the first three whole lines, then half of the fourth: what a kill mid-write would leave.
  size_t cut = 0;
  for (int i = 0; i < kRuns - 1; ++i) cut = full.find('\n', cut) + 1;
  const std::string torn = full.substr(0, cut) + full.substr(cut, (full.size() - cut) / 2);
  writeText(dir + "/runs.jsonl", torn);
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 resumed"), std::string::npos) << r.err;
  EXPECT_EQ(completeLines(dir + "/runs.jsonl"), kRuns);
  expectSameAsReference(dir);
}

TEST_F(BatchE2e, ResumingACompleteBatchRunsNothing) {
  const std::string dir = freshTestDir("complete");
  fs::copy(*reference_, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(kRuns) + " resumed"), std::string::npos) << r.err;
  EXPECT_EQ(readText(dir + "/runs.jsonl"), readText(ref("runs.jsonl")));
}

TEST_F(BatchE2e, ADifferentBatchInTheSameDirectoryIsRefused) {
  const std::string dir = freshTestDir("other");
  fs::copy_file(ref("batch.json"), dir + "/batch.json");
  std::vector<std::string> args = smallBatchArgs(dir, kRuns);
  args[4] = "8";  // --seed 8 instead of 7
  const BatchCliResult r = runStandoffCli(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("seed"), std::string::npos) << r.err;
}

TEST_F(BatchE2e, AFailingRunIsRecordedAndTheBatchCompletes) {
  const std::string dir = freshTestDir("fail");
  // STANDOFF_BATCH_FAIL_RUN=i: the batch gives run i an unknown --set key, so that worker
  // really fails (exit 2 with a message) while the others run normally.
  ::setenv("STANDOFF_BATCH_FAIL_RUN", "1", 1);
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, 2), {"--jobs", "2"}));
  ::unsetenv("STANDOFF_BATCH_FAIL_RUN");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = deterministicRecords(dir + "/runs.jsonl");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["status"], "ok");
  EXPECT_EQ(records[1]["status"], "failed");
  EXPECT_NE(records[1]["error"].get<std::string>().find("batch.forced_failure"), std::string::npos)
      << records[1]["error"];
  const nlohmann::json report = nlohmann::json::parse(readText(dir + "/report.json"));
  EXPECT_EQ(report["runs"]["failed"], 1);
  EXPECT_EQ(report["runs"]["ok"], 1);
  EXPECT_NE(readText(dir + "/report.md").find("batch.forced_failure"), std::string::npos);
}

TEST_F(BatchE2e, ABadScenarioKeyFailsTheBatchAtOnceAndTheFixedCommandRuns) {
  // A mistake every run would share is caught by one `standoff run --check` before any run, and
  // leaves nothing behind that would make the corrected command a "different batch".
  const std::string dir = freshTestDir("badkey");
  const BatchCliResult bad =
      runStandoffCli(with(smallBatchArgs(dir, 2), {"--set", "nmpc.horizon_typo=8"}));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("nmpc.horizon_typo"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/runs.jsonl") &&
               !deterministicRecords(dir + "/runs.jsonl").empty());
  const BatchCliResult fixed = runStandoffCli(smallBatchArgs(dir, 1));
  EXPECT_EQ(fixed.exit_code, 0) << fixed.err;
}

TEST_F(BatchE2e, ARunOverItsTimeoutIsRecordedAsFailed) {
  const std::string dir = freshTestDir("timeout");
  const BatchCliResult r = runStandoffCli(with(smallBatchArgs(dir, 1), {"--run-timeout", "0.001"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto records = deterministicRecords(dir + "/runs.jsonl");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0]["status"], "failed");
  EXPECT_NE(records[0]["error"].get<std::string>().find("timed out"), std::string::npos);
}

TEST_F(BatchE2e, SigtermStopsTheWorkersAndExits130WithoutRecordingThem) {
  const std::string dir = freshTestDir("term");
  common::Subprocess batch = startStandoffCli(with(smallBatchArgs(dir, kRuns), {"--jobs", "2"}),
                                              dir + "/../term_stderr.txt");
  waitUntil([&] { return fs::exists(dir + "/runs/run-0/stderr.log"); });
  batch.terminate();
  EXPECT_EQ(waitForExit(batch), 130);
  const int recorded = completeLines(dir + "/runs.jsonl");
  EXPECT_LT(recorded, kRuns);
  for (const auto& r : deterministicRecords(dir + "/runs.jsonl")) EXPECT_EQ(r["status"], "ok");
  EXPECT_FALSE(fs::exists(dir + "/report.json"));
}

TEST_F(BatchE2e, SweepRunsOneBatchPerValueAndReportsThemSideBySide) {
  const std::string dir = freshTestDir("sweep");
  const BatchCliResult s = runStandoffCli(
      with(smallBatchArgs(dir + "/s", 1), {"--jobs", "2", "--sweep", "control.warmup_s=10,20"}));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const nlohmann::json report = nlohmann::json::parse(readText(dir + "/s/report.json"));
  EXPECT_EQ(report["key"], "control.warmup_s");
  ASSERT_EQ(report["values"].size(), 2u);
  EXPECT_EQ(report["values"][0]["report"]["runs"]["ok"], 1);
  EXPECT_EQ(report["values"][1]["report"]["runs"]["ok"], 1);
  EXPECT_TRUE(fs::exists(dir + "/s/sweep-10/runs.jsonl"));
  EXPECT_TRUE(fs::exists(dir + "/s/sweep-20/report.md"));
  const nlohmann::json run20 =
      nlohmann::json::parse(readText(dir + "/s/sweep-20/runs/run-0/summary.json"));
  EXPECT_DOUBLE_EQ(run20["warmup_s"].get<double>(), 20.0);
}

TEST_F(BatchE2e, MergeOfDifferentBatchesIsRefused) {
  const std::string dir = freshTestDir("mix");
  std::vector<std::string> args = smallBatchArgs(dir + "/other", 1);
  args[4] = "8";
  ASSERT_EQ(runStandoffCli(args).exit_code, 0);
  const BatchCliResult m =
      runStandoffCli({"merge", *reference_, dir + "/other", "--out", dir + "/m"});
  EXPECT_EQ(m.exit_code, 2) << m.err;
}

}  // namespace
}  // namespace standoff::test
