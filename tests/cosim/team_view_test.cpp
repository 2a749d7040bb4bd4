#include "cosim/team_view.h"

#include <cmath>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

TEST(TeamView, TheTeamStartsCompleteWithEqualSpacing) {
  TeamView v(0, 3, 6);
  EXPECT_EQ(v.size(), 3);
  EXPECT_EQ(v.ccwNeighbour(), 1);
  EXPECT_NEAR(*v.desiredOffset(1), 2 * M_PI / 3, 1e-12);
  EXPECT_NEAR(*v.desiredOffset(2), -2 * M_PI / 3, 1e-12);
  EXPECT_FALSE(v.desiredOffset(0));
}

TEST(TeamView, APartnerIsLostOnlyWhenItsNewestMessageIsOlderThanTheTimeout) {
  TeamView v(0, 3, 6);
  for (int step = 0; step <= 12; ++step) {
    v.heard(1, step);
    if (step <= 4) v.heard(2, step);  // slot 2 falls silent after step 4
    v.update(step);
    EXPECT_EQ(v.ageSteps(2), step - std::min(step, 4));
    EXPECT_EQ(v.alive(2), step <= 4 + 6) << step;
    EXPECT_EQ(v.size(), step <= 10 ? 3 : 2) << step;
  }
}

TEST(TeamView, SurvivorsRespaceInSlotOrder) {
  // Slot 1 of four lost: slot 0 now neighbours 2 (ccw) and 3 (cw), 2 pi / 3 apart.
  TeamView v(0, 4, 2);
  for (int j : {2, 3}) v.heard(j, 10);
  v.update(10);
  EXPECT_EQ(v.size(), 3);
  EXPECT_EQ(v.ccwNeighbour(), 2);
  EXPECT_NEAR(*v.desiredOffset(2), 2 * M_PI / 3, 1e-12);
  EXPECT_NEAR(*v.desiredOffset(3), -2 * M_PI / 3, 1e-12);
  EXPECT_FALSE(v.desiredOffset(1));
  EXPECT_NEAR(v.desiredGap(), 2 * M_PI / 3, 1e-12);
}

TEST(TeamView, TwoSurvivorsAreAntipodal) {
  TeamView v(2, 3, 2);
  v.heard(0, 10);
  v.update(10);
  EXPECT_EQ(v.size(), 2);
  EXPECT_EQ(v.ccwNeighbour(), 0);
  EXPECT_NEAR(*v.desiredOffset(0), M_PI, 1e-12);
}

TEST(TeamView, ALoneSurvivorKeepsNoPhase) {
  TeamView v(1, 2, 2);
  v.update(10);
  EXPECT_EQ(v.size(), 1);
  EXPECT_EQ(v.ccwNeighbour(), -1);
  EXPECT_FALSE(v.desiredOffset(0));
  EXPECT_NEAR(v.desiredGap(), 2 * M_PI, 1e-12);
}

TEST(TeamView, APartnerHeardAgainIsReadmitted) {
  TeamView v(0, 2, 3);
  v.update(10);
  EXPECT_FALSE(v.alive(1));
  v.heard(1, 9);  // a delayed message, but recent enough
  v.update(10);
  EXPECT_TRUE(v.alive(1));
  EXPECT_EQ(v.size(), 2);
}

TEST(TeamView, AnOlderMessageArrivingLateDoesNotRejuvenateAPartner) {
  TeamView v(0, 2, 3);
  v.heard(1, 8);
  v.heard(1, 2);
  v.update(10);
  EXPECT_EQ(v.ageSteps(1), 2);
}

}  // namespace
}  // namespace standoff::cosim
