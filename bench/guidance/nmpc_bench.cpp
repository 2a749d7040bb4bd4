// NMPC solve and LVFG step timings. Each NMPC benchmark cycles through 64 random problems
// (tests/guidance/random_problems.h) starting from the same warm starts every time.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "guidance/lvfg.h"
#include "guidance/nmpc_controller.h"
#include "tests/guidance/random_problems.h"

namespace standoff::guidance {
namespace {

void BM_NmpcSolve(benchmark::State& state) {
  NmpcOptions options = state.range(2) ? NmpcOptions{} : NmpcOptions::paperScenario();
  options.horizon = static_cast<int>(state.range(0));
  options.solver = static_cast<NmpcSolver>(state.range(1));
  NmpcController controller(options);
  std::mt19937 rng(7);
  std::vector<RandomProblem> problems;
  for (int i = 0; i < 64; ++i) {
    problems.push_back(makeRandomProblem(options, RandomProblemKind::NearOrbit, 2, rng));
  }
  ControlSequence u;
  size_t i = 0;
  long iterations = 0, evaluations = 0, solves = 0;
  for (auto _ : state) {
    RandomProblem& rp = problems[i++ % problems.size()];
    u = rp.controls;
    const NmpcResult r = controller.solve(rp.problem, u);
    iterations += r.iterations;
    evaluations += r.cost_evaluations;
    ++solves;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["iterations"] = double(iterations) / double(solves);
  state.counters["evaluations"] = double(evaluations) / double(solves);
  state.SetLabel(toString(options.solver));
}

BENCHMARK(BM_NmpcSolve)
    ->ArgNames({"N", "solver", "hard"})
    ->Args({4, 0, 0})
    ->Args({4, 1, 0})
    ->Args({4, 2, 0})
    ->Args({4, 2, 1})
    ->Args({16, 2, 1})
    ->Args({20, 2, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_LvfgStep(benchmark::State& state) {
  LvfgOptions options;
  AircraftLimits limits;
  UavState uav;
  uav << 300.0, -420.0, 0.7, 41.0, 0.05;
  Eigen::Vector2d target(3.0, 2.0), velocity(8.0, 3.0);
  for (auto _ : state) {
    const LvfgCommand c = lvfgCommand(uav, target, velocity, 3.0, kPi, options, limits);
    benchmark::DoNotOptimize(c.u);
    uav(0) += 1e-9;
  }
}
BENCHMARK(BM_LvfgStep);

}  // namespace
}  // namespace standoff::guidance
