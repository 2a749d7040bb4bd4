// Missed detections end to end, on real SUMO and the bundled network: with
// radar.detection_probability < 1 the trackers coast through the misses, fusion uses what it has,
// and summary.json's measured_frac says how many looks returned the car.
#include <gtest/gtest.h>

#include <string>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {

constexpr const char* kShortRun =
    "run --seed 6 --duration 200 --set control.warmup_s=30 --set traffic.warmup_s=60 "
    "--no-progress";

TEST(Detection, SixtyPercentDetectionsAreCountedAndTheTrackStaysUseful) {
  const std::string full = freshDir("detect_full");
  const std::string lossy = freshDir("detect_60");
  ASSERT_EQ(runStandoff(std::string(kShortRun) + " --out " + full).exit_code, 0);
  const CliResult r =
      runStandoff(std::string(kShortRun) + " --set radar.detection_probability=0.6 --out " + lossy);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = readJson(full + "/summary.json");
  const nlohmann::json b = readJson(lossy + "/summary.json");
  for (const char* law : {"nmpc", "lvfg"}) {
    const auto& every = a["guidance"][law];
    const auto& some = b["guidance"][law];
    EXPECT_EQ(every["measured_frac"].get<double>(), 1.0) << law;
    // 2 UAVs x 340 looks after the warm-up: 0.6 within a few standard deviations.
    EXPECT_NEAR(some["measured_frac"].get<double>(), 0.6, 0.06) << law;
    ASSERT_TRUE(some["target_rmse_m"].is_number()) << law;
    EXPECT_LT(some["target_rmse_m"].get<double>(), 2.0 * every["target_rmse_m"].get<double>())
        << law;
    ASSERT_TRUE(some["target_nees"].is_number()) << law;
    EXPECT_LT(some["target_nees"].get<double>(), 10.0) << law;
    EXPECT_LT(some["mean_standoff_error_m"].get<double>(), 40.0) << law;
  }
}

TEST(Detection, ARadarThatCanNeverDetectIsRefusedNamingTheKey) {
  // No look could ever return the car: every tracking metric would be undefined.
  const std::string dir = freshDir("detect_none");
  const CliResult r =
      runStandoff(std::string(kShortRun) + " --set radar.detection_probability=0 --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("radar.detection_probability"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace standoff::test
