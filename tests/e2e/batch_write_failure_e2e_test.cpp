// `standoff merge` / `batch` whose own files cannot be written: exit 4 naming the file (as
// `standoff run`), never exit 1 ("internal error"), and no temporary left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

TEST(BatchWriteFailure, MergeThatCannotWriteItsRunLogExits4NamingIt) {
  const std::string in = freshDir("batch_write_failure_in");
  writeFile(in + "/runs.jsonl",
            "{\"run\":0,\"seed\":5,\"status\":\"failed\",\"error\":\"hand-made\"}\n");
  const std::string out = freshDir("batch_write_failure_out");
  // A folder where the merged runs.jsonl must go: the rename onto it fails.
  fs::create_directories(out + "/runs.jsonl/in-the-way");
  const CliResult r = runStandoff("merge " + in + " --out " + out);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find(out + "/runs.jsonl"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"runs.jsonl"});
}

TEST(BatchWriteFailure, MergeWritesItsFilesWholeWithNoTemporaryLeft) {
  const std::string in = freshDir("batch_write_whole_in");
  writeFile(in + "/runs.jsonl",
            "{\"run\":0,\"seed\":5,\"status\":\"failed\",\"error\":\"hand-made\"}\n");
  const std::string out = freshDir("batch_write_whole_out");
  const CliResult r = runStandoff("merge " + in + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(out))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> expected = {"report.json", "report.md", "runs.jsonl"};
  // The box plot needs python3 with matplotlib; without it the merge says so and skips it.
  if (r.err.find("report_boxplot.png skipped") == std::string::npos)
    expected.insert(expected.begin() + 2, "report_boxplot.png");
  EXPECT_EQ(names, expected) << r.err;
}

}  // namespace
}  // namespace standoff::test
