// NMPC solve and LVFG step timings. BM_NmpcSolve and BM_NmpcIteration cycle through 64 random
// problems (tests/guidance/random_problems.h) starting from the same warm starts every time;
// BM_NmpcDefaultScenario replays problems recorded in the middle of a synthetic chase.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "guidance/lvfg.h"
#include "guidance/nmpc_controller.h"
#include "guidance/section_options.h"
#include "tests/guidance/closed_loop_harness.h"
#include "tests/guidance/random_problems.h"

namespace standoff::guidance {
namespace {

NmpcSolver solverArg(int64_t arg) { return static_cast<NmpcSolver>(arg); }

void BM_NmpcSolve(benchmark::State& state) {
  NmpcOptions options = state.range(2) ? NmpcOptions{} : NmpcOptions::paperScenario();
  options.horizon = static_cast<int>(state.range(0));
  options.solver = solverArg(state.range(1));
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
  // Wall time per outer LM/gradient iteration (both starts pooled): the cost of one step.
  state.counters["per_iteration"] = benchmark::Counter(
      double(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
    ->Args({4, 3, 1})
    ->Args({16, 3, 1})
    ->Args({20, 3, 1})
    ->Unit(benchmark::kMicrosecond);

// How one iteration's cost grows with the horizon: the dense LM (solver 2) vs the Riccati LM
// (solver 3) on the default scenario's options; read the per_iteration counter.
BENCHMARK(BM_NmpcSolve)
    ->Name("BM_NmpcIteration")
    ->ArgNames({"N", "solver", "hard"})
    ->ArgsProduct({{16, 32, 64}, {2, 3}, {1}})
    ->Unit(benchmark::kMicrosecond);

// The default scenario's NMPC options, built from the default sections by the function a chase's
// agentConfig uses (N = 16, exact-lag prediction, angular phase term, orbit restart, hard limits,
// qr = pr / N, qd = pd / N, 30 iterations, tolerance 1e-9), with the solver under test. The
// period is control.Ts's default, 0.5 s (cosim, which holds that section, is not linked here).
NmpcOptions defaultScenarioNmpc(NmpcSolver solver) {
  NmpcOptions n = nmpcOptions(NmpcSection{}, UavSection{}, StandoffSection{}, NmpcOptions{}.ts);
  n.solver = solver;
  return n;
}

struct RecordedSolve {
  NmpcProblem problem;
  ControlSequence warm_start;  // the previous plan, shifted (eq. 58)
};

// Every solve of both UAVs between t = 120 s (end of the warm-up) and 220 s of the synthetic
// chase (closed_loop_harness: stop-and-go and four turns, target estimates with ~10 m errors as
// the fused EKF track has), flown by the dense LM. The same problems serve every solver.
const std::vector<RecordedSolve>& midChaseProblems() {
  static const std::vector<RecordedSolve> recorded = [] {
    std::vector<RecordedSolve> out;
    sim::ClosedLoopConfig config;
    config.nmpc = defaultScenarioNmpc(NmpcSolver::LevenbergMarquardt);
    config.n_uavs = 2;
    config.duration_s = 220.0;
    config.estimate_position_sigma_m = 10.0;
    config.estimate_velocity_sigma_mps = 1.5;
    long call = 0;
    config.before_solve = [&](int, const NmpcProblem& problem, const ControlSequence& warm) {
      const double t = static_cast<double>(call++ / config.n_uavs) * config.nmpc.ts;
      if (t >= 120.0) out.push_back(RecordedSolve{problem, warm});
    };
    sim::runClosedLoop(config);
    return out;
  }();
  return recorded;
}

// One control step of one UAV of the default scenario, as the chase runs it: the shifted warm
// start solved, then the orbit restart, the lower optimum kept.
void BM_NmpcDefaultScenario(benchmark::State& state) {
  const NmpcOptions options = defaultScenarioNmpc(solverArg(state.range(0)));
  NmpcController controller(options);
  const std::vector<RecordedSolve>& problems = midChaseProblems();
  ControlSequence u;
  size_t i = 0;
  long iterations = 0, evaluations = 0, solves = 0;
  for (auto _ : state) {
    const RecordedSolve& s = problems[i++ % problems.size()];
    u = s.warm_start;
    const NmpcResult r = controller.solve(s.problem, u);
    iterations += r.iterations;
    evaluations += r.cost_evaluations;
    ++solves;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["iterations"] = double(iterations) / double(solves);
  state.counters["evaluations"] = double(evaluations) / double(solves);
  state.counters["problems"] = double(problems.size());
  state.SetLabel(toString(options.solver));
}
BENCHMARK(BM_NmpcDefaultScenario)
    ->ArgName("solver")
    ->Arg(static_cast<int>(NmpcSolver::LevenbergMarquardt))
    ->Arg(static_cast<int>(NmpcSolver::Riccati))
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
