// The structured LM (NmpcSolver::Riccati) against the dense LM it replaces, kept as the
// reference: from the same warm starts on the random problems it reaches the same optimum and
// the same plan, inside the box when the limits are hard, at horizons 4 to 64.
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "guidance/nmpc_controller.h"
#include "guidance/random_problems.h"

namespace standoff::guidance {
namespace {

struct Agreement {
  double median_gap = 0.0;   // (J_riccati - J_dense) / J_dense
  double max_gap = 0.0;      // largest |relative gap|
  double median_plan = 0.0;  // max_k |u_riccati - u_dense| in u/umax units
  double max_plan = 0.0;
  bool feasible = true;  // every Riccati control inside the box (checked when hard)
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Agreement compare(NmpcOptions options, int cases, unsigned seed) {
  options.solver = NmpcSolver::LevenbergMarquardt;
  NmpcController dense(options);
  options.solver = NmpcSolver::Riccati;
  NmpcController riccati(options);
  std::mt19937 rng(seed);
  std::vector<double> gaps, plans;
  Agreement a;
  for (int i = 0; i < cases; ++i) {
    const RandomProblemKind kind =
        i % 2 ? RandomProblemKind::PenaltiesActive : RandomProblemKind::NearOrbit;
    RandomProblem rp = makeRandomProblem(options, kind, 2 + i % 3 / 2, rng);
    ControlSequence u_dense = rp.controls, u_riccati = rp.controls;
    const double j_dense = dense.solve(rp.problem, u_dense).cost;
    const double j_riccati = riccati.solve(rp.problem, u_riccati).cost;
    const double gap = (j_riccati - j_dense) / j_dense;
    gaps.push_back(gap);
    a.max_gap = std::max(a.max_gap, std::abs(gap));
    double plan = 0.0;
    for (int k = 0; k < options.horizon; ++k) {
      plan = std::max(plan, std::abs(u_riccati(0, k) - u_dense(0, k)) / options.vmax);
      plan = std::max(plan, std::abs(u_riccati(1, k) - u_dense(1, k)) / options.wmax);
      if (options.hard_limits) a.feasible &= options.limits().within(u_riccati.col(k));
    }
    plans.push_back(plan);
    a.max_plan = std::max(a.max_plan, plan);
  }
  a.median_gap = median(gaps);
  a.median_plan = median(plans);
  return a;
}

void print(const char* label, int horizon, const Agreement& a) {
  std::printf(
      "[riccati vs dense] %-14s N=%-3d gap median %+.2e max %.2e | plan median %.2e max %.2e\n",
      label, horizon, a.median_gap, a.max_gap, a.median_plan, a.max_plan);
}

// Fewer cases at long horizons, where the dense reference costs milliseconds per solve.
int casesFor(int horizon) { return horizon >= 64 ? 20 : 60; }

class RiccatiSolverTest : public ::testing::TestWithParam<int> {};

TEST_P(RiccatiSolverTest, ReachesTheDenseOptimumInsideHardLimits) {
  NmpcOptions options;  // default scenario: hard limits, orbit restart
  options.horizon = GetParam();
  const Agreement a = compare(options, casesFor(options.horizon), 41);
  print("default hard", options.horizon, a);
  EXPECT_LT(std::abs(a.median_gap), 1e-6);
  EXPECT_LT(a.median_plan, 1e-4);
  EXPECT_TRUE(a.feasible);
}

TEST_P(RiccatiSolverTest, ReachesTheDenseOptimumWithSoftLimits) {
  NmpcOptions options = NmpcOptions::paperScenario();  // soft penalties, no restart
  options.solver = NmpcSolver::LevenbergMarquardt;
  options.horizon = GetParam();
  const Agreement a = compare(options, casesFor(options.horizon), 42);
  print("paper soft", options.horizon, a);
  EXPECT_LT(std::abs(a.median_gap), 1e-6);
  EXPECT_LT(a.median_plan, 1e-4);
}

TEST_P(RiccatiSolverTest, ConvergedTightlyBothReachTheSameCost) {
  NmpcOptions options;
  options.horizon = GetParam();
  options.max_iterations = 300;
  options.tolerance = 0.0;
  options.gradient_tolerance = 1e-12;
  const Agreement a = compare(options, casesFor(options.horizon) / 2, 43);
  print("tight hard", options.horizon, a);
  EXPECT_LT(std::abs(a.median_gap), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Horizons, RiccatiSolverTest, ::testing::Values(4, 16, 32, 64));

TEST(RiccatiSolverNameTest, HasItsOwnName) {
  EXPECT_STREQ(toString(NmpcSolver::Riccati), "riccati");
}

}  // namespace
}  // namespace standoff::guidance
