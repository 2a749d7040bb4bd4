// tracking.model = road end to end: real SUMO on the bundled network, the road tracker in every
// UAV, and the fallback to singer for a replay that has no network.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {

constexpr const char* kShortRun =
    "--duration 150 --set control.warmup_s=30 --set traffic.warmup_s=60 --no-progress";

TEST(RoadTracking, BundledNetworkRunsBothLawsOnTheRoadTracker) {
  const std::string dir = freshDir("road_bundled");
  const CliResult r = runStandoff(std::string("run --seed 2 --set tracking.model=road ") +
                                  kShortRun + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = readJson(dir + "/summary.json");
  EXPECT_EQ(s["tracking_model"], "road");
  for (const char* law : {"nmpc", "lvfg"}) {
    const auto& m = s["guidance"][law];
    ASSERT_TRUE(m["target_rmse_m"].is_number()) << law;
    // A working tracker on a 500 m standoff with 5-7.5 m / 2-3.5 deg radars: metres, not tens.
    EXPECT_LT(m["target_rmse_m"].get<double>(), 15.0) << law;
    EXPECT_TRUE(m["target_nees"].is_number()) << law;
    for (const char* horizon : {"2", "4", "8"})
      EXPECT_TRUE(m["prediction_rmse_m"][horizon].is_number()) << law << " " << horizon;
    EXPECT_LT(m["mean_standoff_error_m"].get<double>(), 60.0) << law;
  }
  // The bundled network's 39 fixed-time traffic lights, read from SUMO, reach the prediction.
  EXPECT_EQ(s["tracking_signals"], 39);
  // The effective scenario names the model, so --config DIR/scenario.yaml repeats the run.
  EXPECT_NE(readFile(dir + "/scenario.yaml").find("model: \"road\""), std::string::npos);
}

TEST(RoadTracking, RoadIsTheDefaultAndSingerIsChosenAndRecorded) {
  const std::string dir = freshDir("road_default");
  const CliResult r =
      runStandoff(std::string("run --seed 2 --guidance lvfg ") + kShortRun + " --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(dir + "/summary.json")["tracking_model"], "road");
  const std::string singer = freshDir("road_singer");
  const CliResult s =
      runStandoff(std::string("run --seed 2 --guidance lvfg --set tracking.model=singer ") +
                  kShortRun + " --out " + singer);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(readJson(singer + "/summary.json")["tracking_model"], "singer");
  EXPECT_TRUE(readJson(singer + "/summary.json")["tracking_signals"].is_null());
}

TEST(RoadTracking, WithoutTheLightsThePredictionKnowsNoneAndPredictsOtherwise) {
  const std::string lit = freshDir("road_lights");
  const std::string dark = freshDir("road_no_lights");
  const std::string args = std::string("run --seed 2 --guidance lvfg ") + kShortRun;
  ASSERT_EQ(runStandoff(args + " --out " + lit).exit_code, 0);
  const CliResult r = runStandoff(args + " --set tracking.signals=false --out " + dark);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json on = readJson(lit + "/summary.json");
  const nlohmann::json off = readJson(dark + "/summary.json");
  EXPECT_GT(on["tracking_signals"].get<int>(), 0);
  EXPECT_EQ(off["tracking_signals"], 0);
  // The same drive; the lights change the filter's stopped model and the prediction.
  EXPECT_EQ(on["target"]["route_length_m"], off["target"]["route_length_m"]);
  EXPECT_NE(on["guidance"]["lvfg"]["target_rmse_m"], off["guidance"]["lvfg"]["target_rmse_m"]);
  EXPECT_NE(on["guidance"]["lvfg"]["prediction_rmse_m"]["8"],
            off["guidance"]["lvfg"]["prediction_rmse_m"]["8"]);
}

TEST(RoadTracking, TrajectoryWithoutANetworkFallsBackToSingerAndSaysSo) {
  const std::string dir = freshDir("road_trajectory");
  std::string csv = "t,x,y\n";
  for (int k = 0; k <= 200; ++k)
    csv += std::to_string(0.5 * k) + "," + std::to_string(5.0 * k) + ",0\n";
  writeFile(dir + "_drive.csv", csv);
  const CliResult r = runStandoff("run --trajectory " + dir +
                                  "_drive.csv --duration 60 --set control.warmup_s=10 "
                                  "--set tracking.model=road --no-progress --out " +
                                  dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("tracking.model = road needs a road network"), std::string::npos) << r.err;
  EXPECT_EQ(readJson(dir + "/summary.json")["tracking_model"], "singer");
}

TEST(RoadTracking, UnknownModelIsRefusedNamingTheKeyAndTheChoices) {
  const CliResult r =
      runStandoff("run --check --set tracking.model=imm --out " + freshDir("road_unknown"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tracking.model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("singer, road"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace standoff::test
