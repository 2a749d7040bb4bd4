// solve() must not touch the heap: allocations are counted for the whole executable, and
// repeated solves must leave the count unchanged.
#include <atomic>
#include <cstddef>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "guidance/nmpc_controller.h"
#include "guidance/random_problems.h"

// Eigen allocates with malloc, not operator new, so count at the malloc level: the executable's
// definitions interpose glibc's (Linux/glibc only) and forward to the __libc_* entry points.
namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
}

namespace standoff::guidance {
namespace {

class NmpcAllocationTest : public ::testing::TestWithParam<NmpcSolver> {};

TEST_P(NmpcAllocationTest, RepeatedSolvesAllocateNothing) {
  for (bool hard : {false, true}) {
    NmpcOptions options;
    options.solver = GetParam();
    options.hard_limits = hard;
    NmpcController controller(options);
    std::mt19937 rng(21);
    std::vector<RandomProblem> problems;
    for (int i = 0; i < 20; ++i) {
      problems.push_back(makeRandomProblem(
          options, i % 2 ? RandomProblemKind::PenaltiesActive : RandomProblemKind::NearOrbit, 3,
          rng));
    }
    long iterations = 0;
    const long before = g_allocations.load();
    for (RandomProblem& rp : problems) {
      iterations += controller.solve(rp.problem, rp.controls).iterations;
      NmpcController::shiftWarmStart(rp.controls);
      iterations += controller.solve(rp.problem, rp.controls).iterations;
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << "hard=" << hard;
    EXPECT_GT(iterations, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, NmpcAllocationTest,
                         ::testing::Values(NmpcSolver::Paper, NmpcSolver::ScaledGradient,
                                           NmpcSolver::LevenbergMarquardt));

TEST(NmpcAllocationCounterTest, CounterSeesAnEigenAllocation) {
  const long before = g_allocations.load();
  std::vector<Eigen::MatrixXd> kept;
  kept.emplace_back(Eigen::MatrixXd::Zero(20, 20));
  EXPECT_GT(g_allocations.load() - before, 0);
  EXPECT_EQ(kept.front().sum(), 0.0);
}

}  // namespace
}  // namespace standoff::guidance
