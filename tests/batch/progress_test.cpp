#include "batch/progress.h"

#include <gtest/gtest.h>

namespace standoff::batch {
namespace {

TEST(FormatDuration, UsesTheLargestSensibleUnits) {
  EXPECT_EQ(formatDuration(42), "42s");
  EXPECT_EQ(formatDuration(185), "3m05s");
  EXPECT_EQ(formatDuration(3720), "1h02m");
  EXPECT_EQ(formatDuration(-1), "?");
}

TEST(EstimatedRemaining, ScalesThisSessionsThroughput) {
  BatchProgress p;
  p.total = 10;
  p.recorded = 6;  // 2 of them from an earlier session
  p.finished_session = 4;
  p.elapsed_s = 40;
  EXPECT_DOUBLE_EQ(estimatedRemainingSeconds(p), 40.0);  // 10 s per run, 4 left
}

TEST(EstimatedRemaining, UnknownBeforeTheFirstRun) {
  BatchProgress p;
  p.total = 3;
  EXPECT_LT(estimatedRemainingSeconds(p), 0);
  EXPECT_NE(progressLine(p).find("ETA ?"), std::string::npos);
}

TEST(ProgressBar, FillsInProportionToRecordedRuns) {
  BatchProgress p;
  p.total = 4;
  p.recorded = 2;
  const std::string bar = progressBar(p, 100);
  const size_t filled = std::count(bar.begin(), bar.end(), '#');
  const size_t empty = bar.find(']') - 1 - filled;
  EXPECT_EQ(filled, empty);
  EXPECT_NE(bar.find("2/4 done"), std::string::npos);
}

}  // namespace
}  // namespace standoff::batch
