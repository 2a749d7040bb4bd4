// Closed loop without SUMO (closed_loop_harness): both laws hold the standoff circle and the
// phase spacing under hard actuator limits, the default NMPC beats LVFG, and no applied command
// ever leaves the limits. Functional assertions only, no timing.
#include "tests/guidance/closed_loop_harness.h"

#include <gtest/gtest.h>

namespace standoff::guidance::sim {
namespace {

ClosedLoopConfig twoUavs(Law law, unsigned seed) {
  ClosedLoopConfig config;  // default NMPC scenario, hard limits, mixed drive
  config.law = law;
  config.seed = seed;
  return config;
}

TEST(ClosedLoopTest, DefaultNmpcConvergesToStandoffAndAntipodalPhase) {
  const ClosedLoopResult r = runClosedLoop(twoUavs(Law::Nmpc, 1));
  EXPECT_LT(r.mean_standoff_error_m, 10.0);
  EXPECT_LT(r.max_standoff_error_m, 40.0);
  EXPECT_LT(r.mean_phase_error_deg, 10.0);
}

TEST(ClosedLoopTest, LvfgConvergesToStandoffAndAntipodalPhase) {
  const ClosedLoopResult r = runClosedLoop(twoUavs(Law::Lvfg, 1));
  EXPECT_LT(r.mean_standoff_error_m, 20.0);
  EXPECT_LT(r.mean_phase_error_deg, 15.0);
}

TEST(ClosedLoopTest, DefaultNmpcBeatsLvfgOnStandoffUnderHardLimits) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ClosedLoopResult nmpc = runClosedLoop(twoUavs(Law::Nmpc, seed));
    const ClosedLoopResult lvfg = runClosedLoop(twoUavs(Law::Lvfg, seed));
    EXPECT_LT(nmpc.mean_standoff_error_m, lvfg.mean_standoff_error_m) << "seed " << seed;
  }
}

TEST(ClosedLoopTest, DefaultNmpcBeatsLvfgWithNoisyTargetEstimates) {
  for (unsigned seed : {1u, 2u}) {
    ClosedLoopConfig nmpc = twoUavs(Law::Nmpc, seed);
    nmpc.estimate_position_sigma_m = 10.0;
    nmpc.estimate_velocity_sigma_mps = 1.5;
    ClosedLoopConfig lvfg = nmpc;
    lvfg.law = Law::Lvfg;
    EXPECT_LT(runClosedLoop(nmpc).mean_standoff_error_m, runClosedLoop(lvfg).mean_standoff_error_m)
        << "seed " << seed;
  }
}

TEST(ClosedLoopTest, NoAppliedCommandLeavesTheLimits) {
  for (Law law : {Law::Nmpc, Law::Lvfg}) {
    const ClosedLoopResult r = runClosedLoop(twoUavs(law, 4));
    EXPECT_EQ(r.max_applied_excess, 0.0);
  }
}

TEST(ClosedLoopTest, DefaultNmpcPlansOnlyFeasibleCommands) {
  const ClosedLoopResult r = runClosedLoop(twoUavs(Law::Nmpc, 5));
  EXPECT_EQ(r.limit_violation_frac, 0.0);
}

TEST(ClosedLoopTest, ThreeUavsConvergeTo120DegreeSpacingWithoutCollision) {
  ClosedLoopConfig config = twoUavs(Law::Nmpc, 1);
  config.n_uavs = 3;
  const ClosedLoopResult r = runClosedLoop(config);
  EXPECT_LT(r.mean_phase_error_deg, 10.0);
  EXPECT_LT(r.mean_standoff_error_m, 10.0);
  EXPECT_GT(r.min_separation_m, config.nmpc.rc);
}

TEST(ClosedLoopTest, ThreeUavLvfgAlsoSpreadsOut) {
  ClosedLoopConfig config = twoUavs(Law::Lvfg, 1);
  config.n_uavs = 3;
  const ClosedLoopResult r = runClosedLoop(config);
  EXPECT_LT(r.mean_phase_error_deg, 15.0);
  EXPECT_GT(r.min_separation_m, config.nmpc.rc);
}

TEST(ClosedLoopTest, StationaryTargetIsOrbitedAtTheStandoffDistance) {
  for (Law law : {Law::Nmpc, Law::Lvfg}) {
    ClosedLoopConfig config = twoUavs(law, 2);
    config.drive = TargetDrive::Stationary;
    const ClosedLoopResult r = runClosedLoop(config);
    EXPECT_LT(r.mean_standoff_error_m, 3.0);
    EXPECT_LT(r.mean_phase_error_deg, 3.0);
  }
}

}  // namespace
}  // namespace standoff::guidance::sim
