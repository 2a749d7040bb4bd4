// solve() must not touch the heap: allocations are counted for the whole executable, and
// repeated solves must leave the count unchanged.
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "guidance/nmpc_controller.h"
#include "guidance/random_problems.h"
#include "support/malloc_counter.h"

namespace standoff::guidance {
namespace {

class NmpcAllocationTest : public ::testing::TestWithParam<NmpcSolver> {};

TEST_P(NmpcAllocationTest, RepeatedSolvesAllocateNothing) {
  for (bool hard : {false, true}) {
    NmpcOptions options;
    options.solver = GetParam();
    options.hard_limits = hard;
    options.terminal_cost = hard ? TerminalCost::OrbitTangent : TerminalCost::None;
    NmpcController controller(options);
    std::mt19937 rng(21);
    std::vector<RandomProblem> problems;
    for (int i = 0; i < 20; ++i) {
      problems.push_back(makeRandomProblem(
          options, i % 2 ? RandomProblemKind::PenaltiesActive : RandomProblemKind::NearOrbit, 3,
          rng));
    }
    long iterations = 0;
    const long before = standoff::test::allocationCount();
    for (RandomProblem& rp : problems) {
      iterations += controller.solve(rp.problem, rp.controls).iterations;
      NmpcController::shiftWarmStart(rp.controls);
      iterations += controller.solve(rp.problem, rp.controls).iterations;
    }
    EXPECT_EQ(standoff::test::allocationCount() - before, 0) << "hard=" << hard;
    EXPECT_GT(iterations, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, NmpcAllocationTest,
                         ::testing::Values(NmpcSolver::Paper, NmpcSolver::ScaledGradient,
                                           NmpcSolver::LevenbergMarquardt, NmpcSolver::Riccati));

TEST(NmpcAllocationCounterTest, CounterSeesAnEigenAllocation) {
  const long before = standoff::test::allocationCount();
  std::vector<Eigen::MatrixXd> kept;
  kept.emplace_back(Eigen::MatrixXd::Zero(20, 20));
  EXPECT_GT(standoff::test::allocationCount() - before, 0);
  EXPECT_EQ(kept.front().sum(), 0.0);
}

}  // namespace
}  // namespace standoff::guidance
