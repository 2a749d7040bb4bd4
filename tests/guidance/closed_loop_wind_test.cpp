// Closed loop in a steady wind (closed_loop_harness, no SUMO): told the wind, both laws hold the
// circle nearly as well as in still air and far better than when they plan for still air; the
// applied commands stay inside the limits. Functional assertions only.
#include <string>

#include <gtest/gtest.h>

#include "guidance/wind.h"
#include "tests/guidance/closed_loop_harness.h"

namespace standoff::guidance::sim {
namespace {

ClosedLoopConfig inWind(Law law, unsigned seed, double speed, bool compensation) {
  ClosedLoopConfig config;
  config.law = law;
  config.seed = seed;
  config.wind = steadyWind(speed, 250.0);
  config.wind_compensation = compensation;
  return config;
}

class ClosedLoopWindTest : public ::testing::TestWithParam<Law> {};

TEST_P(ClosedLoopWindTest, CompensatedLawHoldsTheCircleInTenMetresPerSecond) {
  for (unsigned seed : {1u, 2u}) {
    const ClosedLoopResult calm = runClosedLoop(inWind(GetParam(), seed, 0.0, true));
    const ClosedLoopResult windy = runClosedLoop(inWind(GetParam(), seed, 10.0, true));
    const ClosedLoopResult naive = runClosedLoop(inWind(GetParam(), seed, 10.0, false));
    // Measured (seeds 1, 2), calm / compensated / naive: NMPC 2.2 / 4.0 / 16.6 and
    // 3.2 / 4.9 / 18.6 m; LVFG 8.1 / 8.4 / 61.9 and 6.4 / 8.4 / 63.3 m. With airspeed held, a
    // circle over the ground needs the ground speed to swing by twice the wind: a few metres
    // more error, never the naive law's tens.
    EXPECT_LT(windy.mean_standoff_error_m, calm.mean_standoff_error_m + 3.0) << "seed " << seed;
    EXPECT_LT(2.0 * windy.mean_standoff_error_m, naive.mean_standoff_error_m) << "seed " << seed;
    EXPECT_LT(windy.mean_phase_error_deg, 12.0) << "seed " << seed;
    EXPECT_EQ(windy.max_applied_excess, 0.0);
  }
}

std::string lawName(const ::testing::TestParamInfo<Law>& law) {
  return law.param == Law::Nmpc ? "Nmpc" : "Lvfg";
}

INSTANTIATE_TEST_SUITE_P(BothLaws, ClosedLoopWindTest, ::testing::Values(Law::Nmpc, Law::Lvfg),
                         lawName);

}  // namespace
}  // namespace standoff::guidance::sim
