// The NMPC solvers: they reach the optimum of the objective (vs a tightly converged multi-start
// reference), keep every control inside the box when the limits are hard, and report sizes.
#include "guidance/nmpc_controller.h"

#include <algorithm>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "guidance/random_problems.h"

namespace standoff::guidance {
namespace {

// A reference optimum: LM from several starts (the warm start, the nominal guess, and random
// points), many iterations, no tolerance; the lowest cost wins. `same_start` receives the
// reference from the warm start alone (the local optimum the solver under test should reach).
double referenceOptimum(const NmpcOptions& base, const NmpcProblem& problem,
                        const ControlSequence& warm, std::mt19937& rng, double* same_start) {
  NmpcOptions o = base;
  o.solver = NmpcSolver::LevenbergMarquardt;
  o.max_iterations = 500;
  o.tolerance = 0.0;
  o.gradient_tolerance = 0.0;
  NmpcController reference(o);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double best = std::numeric_limits<double>::infinity();
  for (int start = 0; start < 6; ++start) {
    ControlSequence u = warm;
    if (start == 1) reference.initialGuess(u);
    if (start >= 2) {
      for (int k = 0; k < o.horizon; ++k) {
        u(0, k) = o.v0 + o.vmax * unit(rng);
        u(1, k) = o.wmax * unit(rng);
      }
    }
    const double cost = reference.solve(problem, u).cost;
    if (start == 0) *same_start = cost;
    best = std::min(best, cost);
  }
  return best;
}

struct GapStats {
  double median = 0.0;
  double max = 0.0;
  double local_median = 0.0;  // vs the reference from the same warm start
  double local_max = 0.0;
};

std::pair<double, double> medianAndMax(std::vector<double> gaps) {
  std::sort(gaps.begin(), gaps.end());
  return {gaps[gaps.size() / 2], gaps.back()};
}

// Relative gaps (J - J*) / J* of `solver` on `cases` random problems.
GapStats optimalityGaps(NmpcOptions options, NmpcSolver solver, int cases, unsigned seed) {
  std::mt19937 rng(seed);
  options.solver = solver;
  NmpcController controller(options);
  std::vector<double> gaps, local_gaps;
  for (int i = 0; i < cases; ++i) {
    const RandomProblemKind kind =
        i % 2 == 0 ? RandomProblemKind::NearOrbit : RandomProblemKind::PenaltiesActive;
    RandomProblem rp = makeRandomProblem(options, kind, 2, rng);
    double same_start = 0.0;
    const double reference = referenceOptimum(options, rp.problem, rp.controls, rng, &same_start);
    ControlSequence u = rp.controls;
    const double cost = controller.solve(rp.problem, u).cost;
    gaps.push_back(std::max(0.0, (cost - reference) / reference));
    local_gaps.push_back(std::max(0.0, (cost - same_start) / same_start));
  }
  GapStats stats;
  std::tie(stats.median, stats.max) = medianAndMax(gaps);
  std::tie(stats.local_median, stats.local_max) = medianAndMax(local_gaps);
  return stats;
}

void printGaps(const char* label, NmpcSolver solver, const GapStats& s) {
  std::printf(
      "[gap] %-24s %-20s vs best of 6 starts: median %.2e max %.2e | vs same start: median "
      "%.2e max %.2e\n",
      label, toString(solver), s.median, s.max, s.local_median, s.local_max);
}

TEST(NmpcControllerTest, LevenbergMarquardtReachesTheOptimumInThePaperScenario) {
  const NmpcOptions options = NmpcOptions::paperScenario();
  const GapStats lm = optimalityGaps(options, NmpcSolver::LevenbergMarquardt, 100, 11);
  const GapStats paper = optimalityGaps(options, NmpcSolver::Paper, 100, 11);
  const GapStats scaled = optimalityGaps(options, NmpcSolver::ScaledGradient, 100, 11);
  printGaps("paper scenario N=4 soft", NmpcSolver::LevenbergMarquardt, lm);
  printGaps("paper scenario N=4 soft", NmpcSolver::Paper, paper);
  printGaps("paper scenario N=4 soft", NmpcSolver::ScaledGradient, scaled);
  EXPECT_LT(lm.median, 1e-6);
  EXPECT_LE(lm.median, paper.median);
}

TEST(NmpcControllerTest, LevenbergMarquardtReachesTheOptimumInsideHardLimits) {
  const NmpcOptions options;  // default scenario
  const GapStats lm = optimalityGaps(options, NmpcSolver::LevenbergMarquardt, 100, 12);
  const GapStats scaled = optimalityGaps(options, NmpcSolver::ScaledGradient, 100, 12);
  printGaps("default scenario hard", NmpcSolver::LevenbergMarquardt, lm);
  printGaps("default scenario hard", NmpcSolver::ScaledGradient, scaled);
  EXPECT_LT(lm.median, 1e-6);
}

TEST(NmpcControllerTest, HardLimitsKeepEveryControlInsideTheBox) {
  for (NmpcSolver solver : {NmpcSolver::Paper, NmpcSolver::ScaledGradient,
                            NmpcSolver::LevenbergMarquardt, NmpcSolver::Riccati}) {
    NmpcOptions options;
    options.solver = solver;
    NmpcController controller(options);
    std::mt19937 rng(13);
    for (int i = 0; i < 50; ++i) {
      RandomProblem rp = makeRandomProblem(options, RandomProblemKind::PenaltiesActive, 2, rng);
      controller.solve(rp.problem, rp.controls);
      for (int k = 0; k < options.horizon; ++k) {
        EXPECT_TRUE(options.limits().within(rp.controls.col(k))) << toString(solver) << " " << k;
      }
    }
  }
}

TEST(NmpcControllerTest, SolveNeverIncreasesTheCost) {
  NmpcOptions options = NmpcOptions::paperScenario();
  NmpcController controller(options);
  std::mt19937 rng(14);
  for (int i = 0; i < 50; ++i) {
    RandomProblem rp = makeRandomProblem(options, RandomProblemKind::PenaltiesActive, 2, rng);
    const NmpcResult result = controller.solve(rp.problem, rp.controls);
    EXPECT_LE(result.cost, result.initial_cost);
    EXPECT_NEAR(result.cost, controller.objective().cost(rp.problem, rp.controls),
                1e-9 * result.cost);
  }
}

TEST(NmpcControllerTest, OrbitRestartIsNeverWorseThanTheWarmStartAlone) {
  NmpcOptions with_restart;  // the default scenario: hard limits, LM, orbit restart on
  NmpcOptions without_restart = with_restart;
  without_restart.orbit_restart = false;
  NmpcController restarting(with_restart), warm_only(without_restart);
  std::mt19937 rng(16);
  for (int i = 0; i < 50; ++i) {
    RandomProblem rp = makeRandomProblem(with_restart, RandomProblemKind::NearOrbit, 2, rng);
    ControlSequence a = rp.controls, b = rp.controls;
    const NmpcResult r = restarting.solve(rp.problem, a);
    const NmpcResult w = warm_only.solve(rp.problem, b);
    EXPECT_LE(r.cost, w.cost * (1 + 1e-12));
    EXPECT_NEAR(r.cost, restarting.objective().cost(rp.problem, a), 1e-9 * r.cost);
    EXPECT_EQ(r.initial_cost, w.initial_cost);  // reported against the caller's warm start
  }
}

TEST(NmpcControllerTest, MismatchedSizesAreReportedAsInvalidProblem) {
  NmpcOptions options;
  NmpcController controller(options);
  std::mt19937 rng(15);
  RandomProblem rp = makeRandomProblem(options, RandomProblemKind::NearOrbit, 2, rng);
  rp.problem.target_positions.conservativeResize(2, options.horizon);
  const ControlSequence before = rp.controls;
  EXPECT_EQ(controller.solve(rp.problem, rp.controls).status, SolveStatus::InvalidProblem);
  EXPECT_EQ(rp.controls, before);
}

TEST(NmpcControllerTest, InvalidOptionsNameTheField) {
  NmpcOptions options;
  options.step_shrink = 1.5;
  EXPECT_EQ(options.validate().rfind("step_shrink", 0), 0u);
  options = NmpcOptions{};
  options.horizon = 0;
  EXPECT_EQ(options.validate().rfind("horizon", 0), 0u);
  EXPECT_THROW(NmpcController{options}, std::invalid_argument);
  EXPECT_TRUE(NmpcOptions{}.validate().empty());
  EXPECT_TRUE(NmpcOptions::paperScenario().validate().empty());
}

TEST(NmpcControllerTest, InitialGuessIsTheNominalOrbit) {
  NmpcOptions options;
  NmpcController controller(options);
  ControlSequence u;
  controller.initialGuess(u);
  ASSERT_EQ(u.cols(), options.horizon);
  EXPECT_DOUBLE_EQ(u(0, 3), 40.0);
  EXPECT_DOUBLE_EQ(u(1, 3), 40.0 / 500.0);
}

TEST(NmpcControllerTest, ShiftWarmStartDropsTheFirstAndRepeatsTheLast) {
  ControlSequence u(2, 3);
  u << 1, 2, 3, 4, 5, 6;
  NmpcController::shiftWarmStart(u);
  ControlSequence expected(2, 3);
  expected << 2, 3, 3, 5, 6, 6;
  EXPECT_EQ(u, expected);
}

}  // namespace
}  // namespace standoff::guidance
