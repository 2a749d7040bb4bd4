// The tracking metrics' view of a team's fused tracks: the tracker's own prediction (through the
// TargetTracker seam) of the track the guidance used, and that track's position covariance.
#include "cosim/fused_track_sampler.h"

#include <gtest/gtest.h>

#include "cosim/closed_loop.h"
#include "cosim/placement.h"
#include "cosim/team.h"
#include "tracking/ekf_tracker.h"
#include "tracking/target_prediction.h"

namespace standoff::cosim {
namespace {

Eigen::Vector2d targetAt(int step) { return {5.0 * step, 2.0 * step}; }

TEST(FusedTrackSampler, PredictsTheFusedTrackTheGuidanceUsedAtEachHorizon) {
  Scenario s;
  Team team(s, Law::Lvfg, initialPlacement(targetAt(0), s, 5), 7);
  constexpr int kSteps = 30;
  for (int step = 0; step < kSteps; ++step) {
    team.decide(step, targetAt(step));
    team.fly();
  }
  const std::vector<AgentDecision>& decisions = team.decide(kSteps, targetAt(kSteps));
  std::vector<UavSample> samples(team.size());
  for (int i = 0; i < team.size(); ++i) samples[i].has_estimate = decisions[i].has_estimate;
  samples[1].has_estimate = false;  // the sampler must leave such a UAV's entry alone
  std::vector<FusedTrackSample> tracks(team.size());
  tracks[1].predicted[0] = Eigen::Vector2d(-1, -1);

  FusedTrackSampler sampler(s.control.Ts);
  sampler.fill(LawStep{team, decisions, samples}, tracks);

  ASSERT_TRUE(decisions[0].has_estimate);
  const tracking::Track& fused = decisions[0].fused;
  // An independent prediction of the same track by the EKF's own transition, 8 s ahead (the
  // default scenario's tracker is the singer model, an EkfTracker).
  const auto& ekf_tracker = dynamic_cast<const tracking::EkfTracker&>(team.agent(0).tracker());
  const std::vector<Eigen::Vector2d> expected =
      tracking::predictTargetPositions(fused.x, ekf_tracker.ekf().transition(), 16);
  EXPECT_TRUE(tracks[0].predicted[0].isApprox(expected[4]));   // 2 s = 4 periods of 0.5 s
  EXPECT_TRUE(tracks[0].predicted[1].isApprox(expected[8]));   // 4 s
  EXPECT_TRUE(tracks[0].predicted[2].isApprox(expected[16]));  // 8 s
  // The track moves with the target: the 8 s prediction lies ahead of the 2 s one.
  EXPECT_GT((tracks[0].predicted[2] - tracks[0].predicted[0]).dot(Eigen::Vector2d(5, 2)), 0);
  Eigen::Matrix2d position_cov;
  position_cov << fused.P(0, 0), fused.P(0, 3), fused.P(3, 0), fused.P(3, 3);
  EXPECT_EQ(tracks[0].position_cov, position_cov);
  EXPECT_EQ(tracks[1].predicted[0], Eigen::Vector2d(-1, -1));
}

TEST(FusedTrackSampler, ClosedLoopPredictionErrorGrowsWithTheHorizon) {
  // The shipped loop and MetricsObserver on the scripted car (it stops and turns, so the
  // longer the horizon, the more the prediction misses).
  const test::Outcome nmpc = test::fly(Law::Nmpc, Scenario{}, 300);
  const auto& p = nmpc.metrics.prediction_rmse_m;
  ASSERT_TRUE(p[0] && p[1] && p[2]);
  EXPECT_LT(*p[0], *p[1]);
  EXPECT_LT(*p[1], *p[2]);
  EXPECT_GT(*p[0], 0);
  // A fused track that believes itself far better (or worse) than it is would be off by orders
  // of magnitude from the dimension, 2.
  ASSERT_TRUE(nmpc.metrics.target_nees);
  EXPECT_GT(*nmpc.metrics.target_nees, 0.2);
  EXPECT_LT(*nmpc.metrics.target_nees, 20);
}

}  // namespace
}  // namespace standoff::cosim
