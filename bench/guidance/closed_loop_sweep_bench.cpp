// Closed-loop sweep used to choose the NMPC defaults: each benchmark runs one full synthetic
// drive (tests/guidance/closed_loop_harness) and reports the tracking metrics as counters.
// Args: law (0 NMPC, 1 LVFG), horizon N, prediction (0 Euler, 1 ExactLag), solver
// (0 Paper, 1 ScaledGradient, 2 LM, 3 Riccati LM), hard limits (0/1), n UAVs, estimate noise (0
// perfect, 1 Gauss-Markov 10 m / 1.5 m/s, 5 s), phase term (0 Paper, 1 Angular). Metrics are
// averaged over kSeeds initial placements. Soft rows (hard = 0) start from
// NmpcOptions::paperScenario().
#include <algorithm>

#include <benchmark/benchmark.h>

#include "tests/guidance/closed_loop_harness.h"

namespace standoff::guidance::sim {
namespace {

void BM_ClosedLoop(benchmark::State& state) {
  ClosedLoopConfig config;
  if (state.range(4) == 0) config.nmpc = NmpcOptions::paperScenario();
  config.nmpc.phase_term = state.range(7) == 0 ? PhaseTerm::Paper : PhaseTerm::Angular;
  config.law = state.range(0) == 0 ? Law::Nmpc : Law::Lvfg;
  config.nmpc.horizon = static_cast<int>(state.range(1));
  config.nmpc.prediction = state.range(2) == 0 ? Prediction::Euler : Prediction::ExactLag;
  config.nmpc.solver = static_cast<NmpcSolver>(state.range(3));
  config.hard_limits = state.range(4) != 0;
  config.n_uavs = static_cast<int>(state.range(5));
  if (state.range(6) != 0) {
    config.estimate_position_sigma_m = 10.0;
    config.estimate_velocity_sigma_mps = 1.5;
  }
  constexpr int kSeeds = 6;
  double standoff = 0, max_standoff = 0, phase = 0, min_sep = 1e30, viol = 0, solve_us = 0;
  double not_conv = 0;
  for (auto _ : state) {
    for (int seed = 1; seed <= kSeeds; ++seed) {
      config.seed = seed;
      const ClosedLoopResult r = runClosedLoop(config);
      standoff += r.mean_standoff_error_m / kSeeds;
      max_standoff = std::max(max_standoff, r.max_standoff_error_m);
      phase += r.mean_phase_error_deg / kSeeds;
      min_sep = std::min(min_sep, r.min_separation_m);
      viol += r.limit_violation_frac / kSeeds;
      solve_us += r.mean_solve_us / kSeeds;
      not_conv += double(r.not_converged) / r.steps / config.n_uavs / kSeeds;
    }
  }
  state.counters["standoff_m"] = standoff;
  state.counters["max_standoff_m"] = max_standoff;
  state.counters["phase_deg"] = phase;
  state.counters["min_sep_m"] = min_sep;
  state.counters["viol_frac"] = viol;
  state.counters["solve_us"] = solve_us;
  state.counters["not_conv_frac"] = not_conv;
}

void sweep(benchmark::internal::Benchmark* b) {
  b->ArgNames({"law", "N", "pred", "solver", "hard", "n", "noise", "phase"});
  for (int noise : {0, 1}) {
    for (int hard : {1, 0}) b->Args({1, 4, 0, 0, hard, 2, noise, 0});  // LVFG
    for (int n : {4, 8, 12, 16, 20}) {
      for (int pred : {0, 1}) b->Args({0, n, pred, 2, 1, 2, noise, 1});  // LM, hard limits
    }
    b->Args({0, 12, 1, 2, 1, 2, noise, 0});  // default but the paper's phase term
    for (int n : {4, 12}) {
      b->Args({0, n, 1, 1, 1, 2, noise, 1});  // scaled gradient inside the box
      b->Args({0, n, 1, 0, 1, 2, noise, 1});  // paper solver inside the box
    }
    b->Args({0, 4, 0, 0, 0, 2, noise, 0});   // the paper scenario as printed (soft)
    b->Args({0, 4, 0, 2, 0, 2, noise, 0});   // the paper scenario solved by LM (soft)
    b->Args({1, 4, 0, 0, 1, 3, noise, 0});   // three UAVs, LVFG
    b->Args({0, 12, 1, 2, 1, 3, noise, 1});  // three UAVs, default NMPC
  }
  b->Iterations(1)->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_ClosedLoop)->Apply(sweep);

}  // namespace
}  // namespace standoff::guidance::sim
