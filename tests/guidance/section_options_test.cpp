#include "guidance/section_options.h"

#include <gtest/gtest.h>

namespace standoff::guidance {
namespace {

TEST(SectionOptionsTest, EveryNmpcKeyReachesTheSolverOptions) {
  NmpcSection nmpc;
  nmpc.horizon = 24;
  nmpc.solver = NmpcSolver::LevenbergMarquardt;
  nmpc.prediction = Prediction::Euler;
  nmpc.phase_term = PhaseTerm::Paper;
  nmpc.orbit_restart = false;
  nmpc.terminal_cost = TerminalCost::OrbitTangent;
  nmpc.pr = 3e5, nmpc.pd = 4e6, nmpc.pt = 7e4;
  nmpc.rv = 90, nmpc.rw = 40, nmpc.mu_v = 900, nmpc.mu_w = 800, nmpc.mu_c = 700;
  nmpc.max_iterations = 12;
  nmpc.tolerance = 1e-7;
  nmpc.initial_step = 0.2;
  nmpc.step_shrink = 0.6;
  UavSection uav;
  uav.hard_limits = false;
  const NmpcOptions n = nmpcOptions(nmpc, uav, StandoffSection{}, 0.25);
  EXPECT_EQ(n.ts, 0.25);
  EXPECT_EQ(n.horizon, 24);
  EXPECT_EQ(n.solver, NmpcSolver::LevenbergMarquardt);
  EXPECT_EQ(n.prediction, Prediction::Euler);
  EXPECT_EQ(n.phase_term, PhaseTerm::Paper);
  EXPECT_FALSE(n.orbit_restart);
  EXPECT_EQ(n.terminal_cost, TerminalCost::OrbitTangent);
  EXPECT_EQ(n.pr, 3e5);
  EXPECT_EQ(n.pd, 4e6);
  EXPECT_EQ(n.pt, 7e4);
  // qr, qd = -1: the paper's pr/N, pd/N.
  EXPECT_DOUBLE_EQ(n.qr, 3e5 / 24);
  EXPECT_DOUBLE_EQ(n.qd, 4e6 / 24);
  EXPECT_EQ(n.rv, 90);
  EXPECT_EQ(n.rw, 40);
  EXPECT_EQ(n.mu_v, 900);
  EXPECT_EQ(n.mu_w, 800);
  EXPECT_EQ(n.mu_c, 700);
  EXPECT_EQ(n.max_iterations, 12);
  EXPECT_EQ(n.tolerance, 1e-7);
  EXPECT_EQ(n.initial_step, 0.2);
  EXPECT_EQ(n.step_shrink, 0.6);
  EXPECT_FALSE(n.hard_limits);
  EXPECT_TRUE(n.validate().empty()) << n.validate();
}

TEST(SectionOptionsTest, TheDefaultSectionsGiveValidOptions) {
  EXPECT_TRUE(nmpcOptions(NmpcSection{}, UavSection{}, StandoffSection{}, 0.5).validate().empty());
}

}  // namespace
}  // namespace standoff::guidance
