// The decentralised loop without SUMO: radar -> EKF -> link -> fusion -> guidance -> aircraft,
// on a target driving a known path.
#include "cosim/team.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cosim/metrics.h"
#include "cosim/placement.h"

namespace standoff::cosim {
namespace {

// A car that drives east at 10 m/s, stops for 20 s, turns north and drives on.
Eigen::Vector2d carAt(double t) {
  if (t < 100) return {10 * t, 0};
  if (t < 120) return {1000, 0};
  return {1000, 10 * (t - 120)};
}

struct Outcome {
  LawMetrics metrics;
  bool commands_within_limits = true;
};

Outcome fly(Law law, Scenario s, double duration, uint64_t seed = 3) {
  s.warmup_s = 120;
  const auto placement = initialPlacement(carAt(0), s, seed);
  Team team(s, law, placement, seed);
  MetricsAccumulator metrics(s.uavs, MetricsOptions{s.warmup_s, s.Ts, s.rd, s.v0, s.vmax, s.wmax});
  Outcome out;
  const guidance::AircraftLimits limits{s.v0, s.vmax, s.wmax, true};
  for (int k = 0; k * s.Ts <= duration; ++k) {
    const double t = k * s.Ts;
    const auto& d = team.decide(k, carAt(t));
    std::vector<UavSample> samples(team.size());
    for (int i = 0; i < team.size(); ++i) {
      samples[i].position = team.agent(i).state().head<2>();
      samples[i].command = d[i].command;
      samples[i].flown = d[i].flown;
      samples[i].fused_estimate = tracking::positionOf(d[i].fused.x);
      samples[i].own_estimate = tracking::positionOf(team.agent(i).ekf().state());
      samples[i].has_estimate = d[i].has_estimate;
      out.commands_within_limits = out.commands_within_limits && limits.within(d[i].flown);
    }
    metrics.add(t, carAt(t), samples);
    team.fly();
  }
  out.metrics = metrics.result();
  return out;
}

TEST(Team, BothLawsHoldTheCircleAndAntipodalPhaseWithHardLimits) {
  Scenario s;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  const Outcome lvfg = fly(Law::Lvfg, s, 400);
  EXPECT_LT(nmpc.metrics.mean_standoff_error_m, 25);
  EXPECT_LT(lvfg.metrics.mean_standoff_error_m, 40);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg, 20);
  EXPECT_LT(lvfg.metrics.mean_phase_error_deg, 20);
  EXPECT_TRUE(nmpc.commands_within_limits);
  EXPECT_TRUE(lvfg.commands_within_limits);
  EXPECT_GT(nmpc.metrics.min_separation_m, s.rc);
  EXPECT_EQ(nmpc.metrics.limit_violation_frac, 0.0);
}

TEST(Team, FusedEstimateBeatsEachOwnEstimate) {
  Scenario s;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  ASSERT_EQ(nmpc.metrics.target_rmse_single_m.size(), 2u);
  EXPECT_LT(nmpc.metrics.target_rmse_m, nmpc.metrics.target_rmse_single_m[0]);
  EXPECT_LT(nmpc.metrics.target_rmse_m, nmpc.metrics.target_rmse_single_m[1]);
}

TEST(Team, SameSeedGivesTheSameFlight) {
  Scenario s;
  const Outcome a = fly(Law::Nmpc, s, 100, 11);
  const Outcome b = fly(Law::Nmpc, s, 100, 11);
  EXPECT_EQ(a.metrics.mean_standoff_error_m, b.metrics.mean_standoff_error_m);
  EXPECT_EQ(a.metrics.target_rmse_m, b.metrics.target_rmse_m);
}

TEST(Team, DelayedLossyLinkStillConverges) {
  Scenario s;
  s.link_delay_steps = 2;
  s.link_loss_probability = 0.2;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  EXPECT_LT(nmpc.metrics.mean_standoff_error_m, 40);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg, 30);
  EXPECT_GT(nmpc.metrics.min_separation_m, s.rc);
}

TEST(Team, ThreeUavsSpreadToEqualSpacing) {
  Scenario s;
  s.uavs = 3;
  const Outcome nmpc = fly(Law::Nmpc, s, 400);
  EXPECT_LT(nmpc.metrics.mean_phase_error_deg, 20);
  EXPECT_GT(nmpc.metrics.min_separation_m, s.rc);
}

}  // namespace
}  // namespace standoff::cosim
