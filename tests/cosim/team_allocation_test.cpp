// A control step of the team (sense, send, deliver, fuse, predict, guide, fly) must not touch
// the heap once the team has flown its first steps: counted at the malloc level for the whole
// executable, so this is a test program of its own.
#include <gtest/gtest.h>

#include "cosim/fused_track_sampler.h"
#include "cosim/placement.h"
#include "cosim/prediction_metrics.h"
#include "cosim/team.h"
#include "support/malloc_counter.h"

namespace standoff::cosim {
namespace {

using standoff::test::allocationCount;

struct TeamCase {
  Law law;
  int uavs;
  bool fault = false;  // one UAV lost in the middle of the measured steps
};

class TeamAllocationTest : public ::testing::TestWithParam<TeamCase> {};

Eigen::Vector2d targetAt(int step) { return {5.0 * step, 2.0 * step}; }

TEST_P(TeamAllocationTest, ControlStepsAllocateNothing) {
  Scenario s;
  s.uav.count = GetParam().uavs;
  s.link.delay_steps = 2;
  s.link.loss_probability = 0.2;
  s.link.burst_length = 0;
  if (GetParam().fault) {
    s.fault.uav = 1;
    s.fault.at_s = 30 * s.control.Ts;
  }
  const std::vector<guidance::UavState> placement = initialPlacement(targetAt(0), s, 5);
  Team team(s, GetParam().law, placement, 7);
  // Warm-up: the first steps make the EKF tracks and fill the link's delay line.
  constexpr int kWarmup = 5;
  for (int step = 0; step < kWarmup; ++step) {
    team.decide(step, targetAt(step));
    team.fly();
  }
  int estimating = 0, iterations = 0, unconverged = 0;
  const long before = allocationCount();
  for (int step = kWarmup; step < kWarmup + 50; ++step) {
    const std::vector<AgentDecision>& d = team.decide(step, targetAt(step));
    for (int i = 0; i < team.size(); ++i) {
      if (team.lost(i)) continue;  // its entry is its last decision before the loss
      estimating += d[i].has_estimate;
      iterations += d[i].iterations;
      unconverged += !d[i].converged();
    }
    team.fly();
  }
  const long allocations = allocationCount() - before;
  EXPECT_EQ(allocations, 0) << lawName(GetParam().law) << " team of " << s.uav.count;
  // The loop did run the law on an estimate (else zero would prove nothing).
  // The fault takes UAV 1 out for the last 25 of the 50 steps.
  EXPECT_EQ(estimating, GetParam().fault ? 50 * s.uav.count - 25 : 50 * s.uav.count);
  if (GetParam().law == Law::Nmpc) {
    EXPECT_GT(iterations, 0);
  } else {
    EXPECT_EQ(unconverged, 0);  // LVFG has no solver to fail
  }
}

INSTANTIATE_TEST_SUITE_P(LawsAndTeams, TeamAllocationTest,
                         ::testing::Values(TeamCase{Law::Nmpc, 2}, TeamCase{Law::Nmpc, 3},
                                           TeamCase{Law::Lvfg, 2}, TeamCase{Law::Lvfg, 3},
                                           TeamCase{Law::Nmpc, 3, true},
                                           TeamCase{Law::Lvfg, 3, true}),
                         [](const auto& test_case) {  // not `info`: gtest's own parameter
                           return std::string(lawName(test_case.param.law)) +
                                  std::to_string(test_case.param.uavs) +
                                  (test_case.param.fault ? "WithFault" : "");
                         });

TEST(TrackMetricsAllocation, PredictingAndScoringTheFusedTracksAllocatesNothing) {
  // The metrics predict 8 s ahead with their own buffer, longer than the law's horizon, and
  // keep the predictions in a ring until their truths arrive: both sized once.
  Scenario s;
  Team team(s, Law::Lvfg, initialPlacement(targetAt(0), s, 5), 7);
  FusedTrackSampler sampler(s.control.Ts);
  PredictionAccumulator predictions(s.uav.count, s.control.Ts);
  std::vector<UavSample> samples(s.uav.count);
  std::vector<FusedTrackSample> tracks(s.uav.count);
  int scored_steps = 0;
  long allocations = 0;
  for (int step = 0; step < 60; ++step) {
    const std::vector<AgentDecision>& d = team.decide(step, targetAt(step));
    for (int i = 0; i < s.uav.count; ++i) samples[i].has_estimate = d[i].has_estimate;
    const long before = allocationCount();
    sampler.fill(LawStep{team, d, samples}, tracks);
    predictions.beginStep(targetAt(step));
    for (int i = 0; i < s.uav.count; ++i)
      if (samples[i].has_estimate) predictions.keep(i, tracks[i].predicted);
    allocations += allocationCount() - before;
    scored_steps += samples[0].has_estimate;
    team.fly();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(scored_steps, 40);
  EXPECT_TRUE(predictions.rmse()[2]);  // the 8 s predictions were made and scored
}

TEST(TeamAllocationCounter, SeesAnEigenAllocation) {
  // Guards the test itself: if malloc were not interposed, zero would be vacuous.
  const long before = allocationCount();
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(20, 20);
  EXPECT_GT(allocationCount() - before, 0);
  EXPECT_EQ(m.sum(), 0.0);
}

}  // namespace
}  // namespace standoff::cosim
