// Issue 13's excursion without SUMO: a car at 17 m/s stops dead while the two UAVs orbit it, at
// braking times spread over half an orbit so that each relative placement (one UAV ahead of
// the car, on the far side of its orbit) occurs. The standoff error after the stop is measured
// with and without the orbit-tangent terminal cost; neither may stray 80 m from the circle.
// (With perfect target knowledge and no link delay this harness does not reproduce the
// 230-345 m excursions seen on SUMO: the test guards against regressions, it does not yet
// demonstrate a fix.)
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/guidance/closed_loop_harness.h"

namespace standoff::guidance::sim {
namespace {

// Largest |r - rd| after the brake over braking times brake_at + 0, 6.5, ..., 32.5 s.
double worstExcursion(const NmpcOptions& nmpc) {
  double worst = 0.0;
  for (int j = 0; j < 6; ++j) {
    ClosedLoopConfig config;
    config.nmpc = nmpc;
    config.drive = TargetDrive::Braking;
    config.brake_at_s = 150.0 + 6.5 * j;
    config.warmup_s = config.brake_at_s;  // metrics from the brake on
    config.duration_s = config.brake_at_s + 120.0;
    config.seed = 1 + j;
    worst = std::max(worst, runClosedLoop(config).max_standoff_error_m);
  }
  return worst;
}

class ExcursionTest : public ::testing::TestWithParam<NmpcSolver> {};

TEST_P(ExcursionTest, BothUavsStayNearTheCircleWhenTheCarStopsDead) {
  NmpcOptions plain;
  plain.solver = GetParam();
  NmpcOptions tangent = plain;
  tangent.terminal_cost = TerminalCost::OrbitTangent;
  const double without = worstExcursion(plain);
  const double with = worstExcursion(tangent);
  std::printf(
      "[excursion] %s: max |r - rd| after the stop: %.1f m without, %.1f m with the "
      "orbit-tangent terminal cost (pt %.0f)\n",
      toString(GetParam()), without, with, tangent.pt);
  EXPECT_LT(without, 80.0);
  EXPECT_LT(with, 80.0);
}

INSTANTIATE_TEST_SUITE_P(Solvers, ExcursionTest,
                         ::testing::Values(NmpcSolver::LevenbergMarquardt, NmpcSolver::Riccati),
                         [](const ::testing::TestParamInfo<NmpcSolver>& test_case) {
                           return std::string(toString(test_case.param));
                         });

}  // namespace
}  // namespace standoff::guidance::sim
