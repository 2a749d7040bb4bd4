// The chase in wind end to end, on real SUMO and the bundled network: the recorded wind and
// ground speed obey the wind triangle, turbulence is reproducible from the seed, every flown
// command stays inside the limits, and still air is exactly the behaviour without wind.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"

namespace standoff::test {
namespace {

constexpr const char* kShortRun =
    "run --duration 150 --set control.warmup_s=30 --set traffic.warmup_s=60 "
    "--no-progress";
constexpr const char* kWindy =
    " --set wind.speed_mps=8 --set wind.from_deg=270 --set wind.turbulence=moderate";

TEST(Wind, TurbulentWindIsRecordedAndObeysTheWindTriangle) {
  const std::string dir = freshDir("wind_moderate");
  const CliResult r = runStandoff(std::string(kShortRun) + kWindy + " --seed 4 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = record::readTimeseries(dir + "/timeseries.csv");
  ASSERT_FALSE(rows.empty());
  double sum_x = 0, sum_y = 0, spread = 0;
  for (const auto& row : rows) {
    // Ground velocity = airspeed along the heading + the wind at the UAV.
    const double gx = row.v * std::cos(row.psi) + row.wind_x;
    const double gy = row.v * std::sin(row.psi) + row.wind_y;
    ASSERT_NEAR(row.ground_speed, std::hypot(gx, gy), 1e-3) << "t " << row.t;
    sum_x += row.wind_x;
    sum_y += row.wind_y;
    spread += std::hypot(row.wind_x - 8.0, row.wind_y);
  }
  // From the west: towards +x, 8 m/s on average; moderate gusts (sigma ~1.9 m/s per axis).
  EXPECT_NEAR(sum_x / rows.size(), 8.0, 1.0);
  EXPECT_NEAR(sum_y / rows.size(), 0.0, 1.0);
  EXPECT_GT(spread / rows.size(), 0.5);
  const nlohmann::json s = readJson(dir + "/summary.json");
  for (const char* law : {"nmpc", "lvfg"}) {
    const auto& m = s["guidance"][law];
    EXPECT_LT(m["mean_standoff_error_m"].get<double>(), 40.0) << law;
  }
  // The hard limits hold for the flown commands, in the wind too.
  for (const auto& row : rows) {
    ASSERT_LE(std::fabs(row.u_v - 40.0), 10.0 + 1e-9);
    ASSERT_LE(std::fabs(row.u_omega), 0.2 + 1e-9);
  }
  // The effective scenario holds the wind, so --config DIR/scenario.yaml repeats it.
  const std::string yaml = readFile(dir + "/scenario.yaml");
  EXPECT_NE(yaml.find("turbulence: \"moderate\""), std::string::npos) << yaml;
}

TEST(Wind, TheSeedReproducesTheGustsAndAnotherSeedDoesNot) {
  const std::string a = freshDir("wind_seed_a");
  const std::string b = freshDir("wind_seed_b");
  const std::string args = std::string(kShortRun) + kWindy + " --guidance lvfg";
  ASSERT_EQ(runStandoff(args + " --seed 4 --out " + a).exit_code, 0);
  ASSERT_EQ(runStandoff(args + " --seed 4 --out " + b).exit_code, 0);
  // Everything but the wall times (solve_us) repeats.
  EXPECT_EQ(withoutTiming(readJson(a + "/summary.json")),
            withoutTiming(readJson(b + "/summary.json")));
  const auto ra = record::readTimeseries(a + "/timeseries.csv");
  const auto rb = record::readTimeseries(b + "/timeseries.csv");
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t i = 0; i < ra.size(); ++i) {
    ASSERT_EQ(ra[i].wind_x, rb[i].wind_x) << i;
    ASSERT_EQ(ra[i].wind_y, rb[i].wind_y) << i;
    ASSERT_EQ(ra[i].x, rb[i].x) << i;
  }
  // Another seed draws other gusts on another drive.
  const std::string c = freshDir("wind_seed_c");
  ASSERT_EQ(runStandoff(args + " --seed 5 --out " + c).exit_code, 0);
  const auto rc = record::readTimeseries(c + "/timeseries.csv");
  ASSERT_FALSE(rc.empty());
  EXPECT_NE(ra[1].wind_x, rc[1].wind_x);
}

TEST(Wind, StillAirWithCompensationOffFliesExactlyAsStillAir) {
  // In still air the estimate is exactly zero, so compensation cannot change anything.
  const std::string on = freshDir("wind_still_on");
  const std::string off = freshDir("wind_still_off");
  const std::string args = std::string(kShortRun) + " --seed 4";
  ASSERT_EQ(runStandoff(args + " --out " + on).exit_code, 0);
  ASSERT_EQ(runStandoff(args + " --set wind.compensation=false --out " + off).exit_code, 0);
  EXPECT_EQ(withoutTiming(readJson(on + "/summary.json"))["guidance"],
            withoutTiming(readJson(off + "/summary.json"))["guidance"]);
}

TEST(Wind, OutOfRangeWindIsRefusedNamingTheKey) {
  const std::string dir = freshDir("wind_bad");
  const CliResult r = runStandoff(std::string(kShortRun) + " --set wind.speed_mps=-1 --out " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("wind.speed_mps"), std::string::npos) << r.err;
  const CliResult t =
      runStandoff(std::string(kShortRun) + " --set wind.turbulence=gale --out " + dir);
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find("wind.turbulence"), std::string::npos) << t.err;
}

}  // namespace
}  // namespace standoff::test
