#include "batch/batch_options.h"

#include <set>

#include <limits>

#include <gtest/gtest.h>

namespace standoff::batch {
namespace {

TEST(BatchRunSeed, IsAPositiveIntThatDependsOnlyOnSeedAndIndex) {
  std::set<int64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const int64_t s = batchRunSeed(1, i);
    EXPECT_GE(s, 1);
    EXPECT_LE(s, 2147483647);
    EXPECT_EQ(s, batchRunSeed(1, i));
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_NE(batchRunSeed(1, 0), batchRunSeed(2, 0));
}

TEST(ParseShard, AcceptsIndexSlashCount) {
  Shard s;
  EXPECT_EQ(parseShard("2/5", s), "");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
}

TEST(ParseShard, RejectsIndexOutOfRangeAndGarbage) {
  Shard s;
  EXPECT_NE(parseShard("5/5", s), "");
  EXPECT_NE(parseShard("0/0", s), "");
  EXPECT_NE(parseShard("1", s), "");
  EXPECT_NE(parseShard("a/b", s), "");
  EXPECT_NE(parseShard("-1/2", s), "");
}

TEST(ShardRunIndices, ShardsPartitionTheRuns) {
  EXPECT_EQ(shardRunIndices(7, {0, 3}), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(shardRunIndices(7, {1, 3}), (std::vector<int>{1, 4}));
  EXPECT_EQ(shardRunIndices(7, {2, 3}), (std::vector<int>{2, 5}));
  EXPECT_EQ(shardRunIndices(3, {0, 1}), (std::vector<int>{0, 1, 2}));
}

TEST(BatchOptionsValidate, NamesTheBadField) {
  BatchOptions o;
  o.runs = 3;
  o.out_dir = "x";
  EXPECT_EQ(o.validate(), "");
  o.jobs = 0;
  EXPECT_EQ(o.validate().rfind("jobs:", 0), 0u) << o.validate();
  o.jobs = 1;
  o.runs = 0;
  EXPECT_EQ(o.validate().rfind("runs:", 0), 0u) << o.validate();
}

TEST(BatchOptions, DefaultTimeoutGrowsWithDuration) {
  BatchOptions o;
  o.duration_s = 100;
  EXPECT_DOUBLE_EQ(o.effectiveRunTimeout(), 120 + 2000);
  o.run_timeout_s = 5;
  EXPECT_DOUBLE_EQ(o.effectiveRunTimeout(), 5);
}

TEST(ParseSweep, SplitsKeyAndValues) {
  SweepSpec s;
  EXPECT_EQ(parseSweep("nmpc.horizon=2,4,8", s), "");
  EXPECT_EQ(s.key, "nmpc.horizon");
  EXPECT_EQ(s.values, (std::vector<std::string>{"2", "4", "8"}));
}

TEST(ParseSweep, RejectsEmptyOrRepeatedValues) {
  SweepSpec s;
  EXPECT_NE(parseSweep("nmpc.horizon=2,,8", s), "");
  EXPECT_NE(parseSweep("nmpc.horizon=2,2", s), "");
  EXPECT_NE(parseSweep("=2", s), "");
  EXPECT_NE(parseSweep("nmpc.horizon", s), "");
}

TEST(ParseSweep, RejectsValuesThatWouldShareAFolder) {
  SweepSpec s;
  const std::string error = parseSweep("name=a/b,a_b", s);
  EXPECT_NE(error.find("sweep-a_b"), std::string::npos) << error;
}

TEST(SweepDirectoryName, CannotEscapeTheOutputDirectory) {
  EXPECT_EQ(sweepDirectoryName("0.5"), "sweep-0.5");
  EXPECT_EQ(sweepDirectoryName("../x"), "sweep-.._x");
}

TEST(BatchOptionsValidate, BoundsRunsAndDuration) {
  BatchOptions o;
  o.runs = 1000000;
  o.out_dir = "x";
  EXPECT_EQ(o.validate(), "");
  o.runs = 2000000000;  // planned up front, this once reached 16 GB before any run
  EXPECT_EQ(o.validate().rfind("runs:", 0), 0u) << o.validate();
  o.runs = 1;
  o.duration_s = 1e15;
  EXPECT_EQ(o.validate().rfind("duration_s:", 0), 0u) << o.validate();
  o.duration_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(o.validate().rfind("duration_s:", 0), 0u) << o.validate();
  o.duration_s = 600;
  o.jobs = 1000000000;
  EXPECT_EQ(o.validate().rfind("jobs:", 0), 0u) << o.validate();
}

}  // namespace
}  // namespace standoff::batch
