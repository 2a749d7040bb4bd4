// Closed loop without SUMO (closed_loop_harness): both laws hold the standoff circle and the
// phase spacing under hard actuator limits, the default NMPC beats LVFG, and no applied command
// ever leaves the limits. The NMPC behaviours hold with the dense LM and with the Riccati LM.
// Functional assertions only, no timing.
#include "tests/guidance/closed_loop_harness.h"

#include <gtest/gtest.h>

namespace standoff::guidance::sim {
namespace {

ClosedLoopConfig twoUavs(Law law, unsigned seed, NmpcSolver solver = NmpcOptions{}.solver) {
  ClosedLoopConfig config;  // default NMPC scenario, hard limits, mixed drive
  config.law = law;
  config.seed = seed;
  config.nmpc.solver = solver;
  return config;
}

class ClosedLoopNmpcTest : public ::testing::TestWithParam<NmpcSolver> {
 protected:
  ClosedLoopConfig nmpc(unsigned seed) const { return twoUavs(Law::Nmpc, seed, GetParam()); }
};

TEST_P(ClosedLoopNmpcTest, DefaultNmpcConvergesToStandoffAndAntipodalPhase) {
  const ClosedLoopResult r = runClosedLoop(nmpc(1));
  EXPECT_LT(r.mean_standoff_error_m, 10.0);
  EXPECT_LT(r.max_standoff_error_m, 40.0);
  EXPECT_LT(r.mean_phase_error_deg, 10.0);
}

TEST(ClosedLoopTest, LvfgConvergesToStandoffAndAntipodalPhase) {
  const ClosedLoopResult r = runClosedLoop(twoUavs(Law::Lvfg, 1));
  EXPECT_LT(r.mean_standoff_error_m, 20.0);
  EXPECT_LT(r.mean_phase_error_deg, 15.0);
}

TEST_P(ClosedLoopNmpcTest, DefaultNmpcBeatsLvfgOnStandoffUnderHardLimits) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ClosedLoopResult nmpc_result = runClosedLoop(nmpc(seed));
    const ClosedLoopResult lvfg = runClosedLoop(twoUavs(Law::Lvfg, seed));
    EXPECT_LT(nmpc_result.mean_standoff_error_m, lvfg.mean_standoff_error_m) << "seed " << seed;
  }
}

TEST_P(ClosedLoopNmpcTest, DefaultNmpcBeatsLvfgWithNoisyTargetEstimates) {
  for (unsigned seed : {1u, 2u}) {
    ClosedLoopConfig noisy = nmpc(seed);
    noisy.estimate_position_sigma_m = 10.0;
    noisy.estimate_velocity_sigma_mps = 1.5;
    ClosedLoopConfig lvfg = noisy;
    lvfg.law = Law::Lvfg;
    EXPECT_LT(runClosedLoop(noisy).mean_standoff_error_m, runClosedLoop(lvfg).mean_standoff_error_m)
        << "seed " << seed;
  }
}

TEST_P(ClosedLoopNmpcTest, NoAppliedCommandLeavesTheLimits) {
  EXPECT_EQ(runClosedLoop(nmpc(4)).max_applied_excess, 0.0);
}

TEST(ClosedLoopTest, NoAppliedLvfgCommandLeavesTheLimits) {
  EXPECT_EQ(runClosedLoop(twoUavs(Law::Lvfg, 4)).max_applied_excess, 0.0);
}

TEST_P(ClosedLoopNmpcTest, DefaultNmpcPlansOnlyFeasibleCommands) {
  const ClosedLoopResult r = runClosedLoop(nmpc(5));
  EXPECT_EQ(r.limit_violation_frac, 0.0);
}

TEST_P(ClosedLoopNmpcTest, ThreeUavsConvergeTo120DegreeSpacingWithoutCollision) {
  ClosedLoopConfig config = nmpc(1);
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

TEST_P(ClosedLoopNmpcTest, StationaryTargetIsOrbitedAtTheStandoffDistance) {
  ClosedLoopConfig config = nmpc(2);
  config.drive = TargetDrive::Stationary;
  const ClosedLoopResult r = runClosedLoop(config);
  EXPECT_LT(r.mean_standoff_error_m, 3.0);
  EXPECT_LT(r.mean_phase_error_deg, 3.0);
}

TEST(ClosedLoopTest, StationaryTargetIsOrbitedByLvfgAtTheStandoffDistance) {
  ClosedLoopConfig config = twoUavs(Law::Lvfg, 2);
  config.drive = TargetDrive::Stationary;
  const ClosedLoopResult r = runClosedLoop(config);
  EXPECT_LT(r.mean_standoff_error_m, 3.0);
  EXPECT_LT(r.mean_phase_error_deg, 3.0);
}

INSTANTIATE_TEST_SUITE_P(Solvers, ClosedLoopNmpcTest,
                         ::testing::Values(NmpcSolver::LevenbergMarquardt, NmpcSolver::Riccati),
                         [](const ::testing::TestParamInfo<NmpcSolver>& test_case) {
                           return std::string(toString(test_case.param));
                         });

}  // namespace
}  // namespace standoff::guidance::sim
