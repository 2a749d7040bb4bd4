#include "batch/run_log.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace standoff::batch {
namespace {

std::string tempFile(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "run_log_" + std::to_string(::getpid()) + "_" +
                           testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunLog, TornLastLineIsTruncatedAwayOnOpen) {
  const std::string whole = "{\"run\":0,\"seed\":5,\"status\":\"ok\"}\n";
  const std::string path = tempFile("runs.jsonl", whole + "{\"run\":1,\"seed\":7,\"sta");
  RunLog log(path);
  EXPECT_EQ(log.records().size(), 1u);
  EXPECT_TRUE(log.contains(0));
  EXPECT_FALSE(log.contains(1));
  EXPECT_GT(log.discardedTornBytes(), 0u);
  EXPECT_EQ(slurp(path), whole);
}

TEST(RunLog, AppendWritesOneWholeLine) {
  const std::string path = tempFile("runs.jsonl", "");
  {
    RunLog log(path);
    log.append({{"run", 3}, {"seed", 9}, {"status", "failed"}, {"error", "boom"}});
    EXPECT_TRUE(log.contains(3));
  }
  const std::string text = slurp(path);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_EQ(nlohmann::json::parse(text)["error"], "boom");
}

TEST(RunLog, ReopeningKeepsEarlierRecords) {
  const std::string path = tempFile("runs.jsonl", "");
  { RunLog(path).append({{"run", 0}, {"seed", 1}, {"status", "ok"}}); }
  { RunLog(path).append({{"run", 1}, {"seed", 2}, {"status", "ok"}}); }
  RunLog log(path);
  EXPECT_EQ(log.records().size(), 2u);
  EXPECT_EQ(log.discardedTornBytes(), 0u);
}

TEST(RunLog, MissingFileIsAnEmptyLog) {
  const std::string path = tempFile("x", "");
  std::filesystem::remove(path);
  EXPECT_TRUE(readRunLog(path).records.empty());
}

TEST(RunLog, ReadingDoesNotTruncate) {
  const std::string text = "{\"run\":0,\"seed\":5}\n{\"run\":1";
  const std::string path = tempFile("runs.jsonl", text);
  const RunLogContents c = readRunLog(path);
  EXPECT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.torn_bytes, 8u);
  EXPECT_EQ(slurp(path), text);
}

TEST(RunLog, CorruptCompleteLineIsAnErrorNamingTheLine) {
  const std::string path = tempFile("runs.jsonl", "{\"run\":0}\nnot json\n");
  try {
    readRunLog(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

TEST(DeduplicateRuns, KeepsOneRecordPerRunSortedByIndex) {
  const auto runs = deduplicateRuns({{{"run", 2}, {"seed", 3}, {"status", "ok"}},
                                     {{"run", 0}, {"seed", 1}, {"status", "ok"}},
                                     {{"run", 2}, {"seed", 3}, {"status", "ok"}}});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0]["run"], 0);
  EXPECT_EQ(runs[1]["run"], 2);
}

TEST(DeduplicateRuns, PrefersTheSuccessfulRecord) {
  const auto runs = deduplicateRuns({{{"run", 1}, {"seed", 3}, {"status", "failed"}},
                                     {{"run", 1}, {"seed", 3}, {"status", "ok"}}});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0]["status"], "ok");
}

TEST(DeduplicateRuns, RefusesTheSameRunWithDifferentSeeds) {
  EXPECT_THROW(deduplicateRuns({{{"run", 1}, {"seed", 3}}, {{"run", 1}, {"seed", 4}}}),
               std::runtime_error);
}

TEST(RunLog, CorruptMiddleLineIsARunLogErrorNotATornLine) {
  const std::string path =
      tempFile("runs.jsonl",
               "{\"run\":0,\"status\":\"ok\"}\n{\"run\":1,\"sta\n{\"run\":2,\"status\":\"ok\"}\n");
  try {
    RunLog log(path);
    FAIL() << "expected an error";
  } catch (const RunLogError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
  }
  // Nothing was cut away: the user's file is left for them to repair.
  EXPECT_NE(slurp(path).find("{\"run\":2"), std::string::npos);
}

TEST(RunLog, StatusOfAnotherTypeIsRefusedByLine) {
  const std::string path = tempFile("runs.jsonl", "{\"run\":0,\"status\":7}\n");
  try {
    readRunLog(path);
    FAIL() << "expected an error";
  } catch (const RunLogError& e) {
    EXPECT_NE(std::string(e.what()).find(":1:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace standoff::batch
