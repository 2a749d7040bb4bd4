// The loss of a UAV in the closed loop without SUMO: the survivors learn of it only from its
// silence, re-space over who is left and keep the circle.
#include <gtest/gtest.h>

#include "cosim/closed_loop.h"

namespace standoff::cosim {
namespace {

using test::fly;
using test::Outcome;

constexpr double kLossAt = 200;

Scenario threeLosingOne() {
  Scenario s;
  s.uav.count = 3;
  s.fault.uav = 1;
  s.fault.at_s = kLossAt;
  return s;
}

TEST(Fault, LossOfOneOfThreeLeavesTheOtherTwoAntipodal) {
  const Scenario s = threeLosingOne();
  for (Law law : {Law::Nmpc, Law::Lvfg}) {
    const Outcome o = fly(law, s, 500, 3, kLossAt + 150);
    ASSERT_TRUE(o.fault) << lawName(law);
    EXPECT_EQ(o.fault->survivors, 2);
    EXPECT_TRUE(o.fault->respace_time_s) << lawName(law);
    EXPECT_LT(o.late.mean_phase_error_deg.value(), 10) << lawName(law);
    EXPECT_LT(o.late.mean_standoff_error_m.value(), 30) << lawName(law);
    EXPECT_GT(o.metrics.min_separation_m.value(), s.standoff.rc) << lawName(law);
  }
}

TEST(Fault, LoneSurvivorOfTwoKeepsTheStandoffCircle) {
  Scenario s;
  s.fault.uav = 0;
  s.fault.at_s = kLossAt;
  for (Law law : {Law::Nmpc, Law::Lvfg}) {
    const Outcome o = fly(law, s, 450, 3, kLossAt + 50);
    ASSERT_TRUE(o.fault) << lawName(law);
    EXPECT_EQ(o.fault->survivors, 1);
    EXPECT_FALSE(o.fault->after.mean_phase_error_deg);  // no phase to keep alone
    EXPECT_LT(o.late.mean_standoff_error_m.value(), 25) << lawName(law);
  }
}

TEST(Fault, SurvivorsRespaceOverADelayedLossyLinkWithAndWithoutBursts) {
  for (double burst : {0.0, 3.0}) {
    Scenario s = threeLosingOne();
    s.link.delay_steps = 2;
    s.link.loss_probability = 0.2;
    s.link.burst_length = burst;
    const Outcome o = fly(Law::Nmpc, s, 500, 3, kLossAt + 150);
    ASSERT_TRUE(o.fault);
    EXPECT_TRUE(o.fault->respace_time_s) << "burst " << burst;
    EXPECT_LT(o.late.mean_phase_error_deg.value(), 15) << "burst " << burst;
    EXPECT_LT(o.late.mean_standoff_error_m.value(), 40) << "burst " << burst;
    EXPECT_GT(o.metrics.min_separation_m.value(), s.standoff.rc) << "burst " << burst;
  }
}

// The first step at which a survivor no longer counts the lost UAV in its team, or -1.
int firstStepWithoutTheLostUav(const Scenario& s) {
  int first = -1;
  fly(Law::Nmpc, s, kLossAt + 20, 3, 1e9, [&](int step, double, const Team& team) {
    for (int i = 0; i < team.size(); ++i)
      if (!team.lost(i) && !team.agent(i).teamView().alive(s.fault.uav) && first < 0) first = step;
  });
  return first;
}

TEST(Fault, SurvivorsNoticeTheLossOnlyAfterTheTimeout) {
  Scenario s = threeLosingOne();
  const int loss_step = static_cast<int>(kLossAt / s.control.Ts);
  for (int delay : {0, 2}) {
    s.link.delay_steps = delay;
    // The lost UAV's last message was sent at loss_step - 1; it is too old after timeout steps.
    EXPECT_EQ(firstStepWithoutTheLostUav(s), loss_step + s.link.timeout_steps) << "delay " << delay;
  }
  s.link.delay_steps = 0;
  s.link.timeout_steps = 20;
  EXPECT_EQ(firstStepWithoutTheLostUav(s), loss_step + 20);
}

TEST(Fault, ReportedDetectionTimeIsTheTimeout) {
  const Scenario s = threeLosingOne();
  const Outcome o = fly(Law::Lvfg, s, kLossAt + 20);
  ASSERT_TRUE(o.fault);
  EXPECT_DOUBLE_EQ(o.fault->at_s, kLossAt);
  ASSERT_TRUE(o.fault->detected_s);
  EXPECT_DOUBLE_EQ(*o.fault->detected_s, s.link.timeout_steps * s.control.Ts);
}

TEST(Fault, APartnerSilentThroughALossBurstIsTakenBackWhenHeardAgain) {
  Scenario s;
  s.uav.count = 3;
  s.link.delay_steps = 2;
  s.link.loss_probability = 0.2;
  s.link.burst_length = 3;  // bursts longer than the timeout are common
  int dropped = 0, readmitted = 0;
  std::vector<bool> was_alive(9, true);
  const Outcome o = fly(Law::Nmpc, s, 300, 3, 1e9, [&](int, double, const Team& team) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const bool alive = team.agent(i).teamView().alive(j);
        dropped += was_alive[3 * i + j] && !alive;
        readmitted += !was_alive[3 * i + j] && alive;
        was_alive[3 * i + j] = alive;
      }
  });
  EXPECT_GT(dropped, 0);
  EXPECT_GE(readmitted, dropped - 6);  // every drop but possibly one per link at the very end
  EXPECT_GT(readmitted, 0);
  EXPECT_GT(o.metrics.min_separation_m.value(), s.standoff.rc);
}

TEST(Fault, NoFaultNoReportAndNobodyIsEverTakenAsLost) {
  Scenario s;
  s.uav.count = 3;
  bool dropped = false;
  const Outcome o = fly(Law::Nmpc, s, 300, 3, 1e9, [&](int, double, const Team& team) {
    for (int i = 0; i < team.size(); ++i) dropped = dropped || team.agent(i).teamView().size() != 3;
  });
  EXPECT_FALSE(o.fault);
  EXPECT_FALSE(dropped);
}

}  // namespace
}  // namespace standoff::cosim
