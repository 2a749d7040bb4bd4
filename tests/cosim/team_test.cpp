// The decentralised loop without SUMO: radar -> EKF -> link -> fusion -> guidance -> aircraft,
// on a target driving a known path.
#include "cosim/team.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "cosim/closed_loop.h"
#include "cosim/placement.h"

namespace standoff::cosim {
namespace {

using test::fly;
using test::Outcome;

TEST(Team, BothLawsHoldTheCircleAndAntipodalPhaseWithHardLimits) {
  Scenario s;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  const Outcome lvfg = fly(Law::Lvfg, s, 400);
  EXPECT_LT(nmpc.metrics.mean_standoff_error_m.value(), 25);
  EXPECT_LT(lvfg.metrics.mean_standoff_error_m.value(), 40);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg.value(), 20);
  EXPECT_LT(lvfg.metrics.mean_phase_error_deg.value(), 20);
  EXPECT_TRUE(nmpc.commands_within_limits);
  EXPECT_TRUE(lvfg.commands_within_limits);
  EXPECT_GT(nmpc.metrics.min_separation_m.value(), s.standoff.rc);
  EXPECT_EQ(nmpc.metrics.limit_violation_frac.value(), 0.0);
}

TEST(Team, FusedEstimateBeatsEachOwnEstimate) {
  Scenario s;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  ASSERT_EQ(nmpc.metrics.target_rmse_single_m.size(), 2u);
  EXPECT_LT(nmpc.metrics.target_rmse_m.value(), nmpc.metrics.target_rmse_single_m[0].value());
  EXPECT_LT(nmpc.metrics.target_rmse_m.value(), nmpc.metrics.target_rmse_single_m[1].value());
}

TEST(Team, SameSeedGivesTheSameFlight) {
  Scenario s;
  // Longer than the closed loop's 120 s warm-up, so the metrics exist (at 100 s they were all
  // empty, and the comparison could not fail).
  const Outcome a = fly(Law::Nmpc, s, 140, 11);
  const Outcome b = fly(Law::Nmpc, s, 140, 11);
  EXPECT_EQ(a.metrics.mean_standoff_error_m.value(), b.metrics.mean_standoff_error_m.value());
  EXPECT_EQ(a.metrics.target_rmse_m.value(), b.metrics.target_rmse_m.value());
}

TEST(Team, DelayedLossyLinkStillConverges) {
  Scenario s;
  s.link.delay_steps = 2;
  s.link.loss_probability = 0.2;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  EXPECT_LT(nmpc.metrics.mean_standoff_error_m.value(), 40);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg.value(), 30);
  EXPECT_GT(nmpc.metrics.min_separation_m.value(), s.standoff.rc);
}

TEST(Team, ThreeUavsSpreadToEqualSpacing) {
  Scenario s;
  s.uav.count = 3;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg.value(), 20);
  EXPECT_GT(nmpc.metrics.min_separation_m.value(), s.standoff.rc);
}

TEST(Team, FaultStepIsOverflowFree) {
  EXPECT_EQ(faultStep(0, 0.5), 0);
  EXPECT_EQ(faultStep(150, 0.5), 300);
  EXPECT_EQ(faultStep(150.2, 0.5), 301);
  // A fault after any run's end never happens (an int cast of 1e300 / Ts lost the UAV at t = 0).
  for (double at : {3e9, 1e18, 1e300, std::numeric_limits<double>::max()})
    EXPECT_GT(faultStep(at, 0.5), int64_t{std::numeric_limits<int>::max()}) << at;
}

TEST(Team, HugeFaultTimeNeverLosesTheUav) {
  Scenario s;
  s.fault.uav = 0;
  s.fault.at_s = 1e300;
  const std::vector<guidance::UavState> placement = initialPlacement(Eigen::Vector2d(0, 0), s, 42);
  Team team(s, Law::Lvfg, placement, 1);
  for (int step = 0; step < 3; ++step) {
    team.decide(step, Eigen::Vector2d(0, 0));
    team.fly();
  }
  EXPECT_FALSE(team.lost(0));
}

}  // namespace
}  // namespace standoff::cosim
