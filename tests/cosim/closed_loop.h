#pragma once
// The decentralised loop without SUMO, as the team tests fly it: radar -> EKF -> link -> fusion
// -> guidance -> aircraft, on a car that drives a known path, with the run's metrics.
#include <functional>
#include <optional>
#include <vector>

#include "cosim/fault_metrics.h"
#include "cosim/metrics.h"
#include "cosim/placement.h"
#include "cosim/team.h"

namespace standoff::cosim::test {

// A car that drives east at 10 m/s, stops for 20 s, turns north and drives on.
inline Eigen::Vector2d carAt(double t) {
  if (t < 100) return {10 * t, 0};
  if (t < 120) return {1000, 0};
  return {1000, 10 * (t - 120)};
}

struct Outcome {
  LawMetrics metrics;                // the contract's metrics, warm-up 120 s
  LawMetrics late;                   // the same over t >= late_from_s only
  std::optional<FaultReport> fault;  // when the scenario's fault happened
  bool commands_within_limits = true;
};

// Called after every control step's decisions, before the team flies.
using StepObserver = std::function<void(int step, double t, const Team& team)>;

inline Outcome fly(Law law, Scenario s, double duration, uint64_t seed = 3,
                   double late_from_s = 1e9, const StepObserver& observe = {}) {
  s.warmup_s = 120;
  const auto placement = initialPlacement(carAt(0), s, seed);
  Team team(s, law, placement, seed);
  const MetricsOptions mo{s.warmup_s, s.Ts, s.rd, s.v0, s.vmax, s.wmax};
  MetricsAccumulator metrics(s.uavs, mo);
  MetricsOptions late_options = mo;
  late_options.warmup_s = late_from_s;
  MetricsAccumulator late(s.uavs, late_options);
  FaultOptions fo;
  fo.uav = s.fault_uav;
  fo.warmup_s = s.warmup_s;
  fo.rd = s.rd;
  FaultAccumulator fault(fo);
  Outcome out;
  const guidance::AircraftLimits limits{s.v0, s.vmax, s.wmax, true};
  for (int k = 0; k * s.Ts <= duration; ++k) {
    const double t = k * s.Ts;
    const auto& d = team.decide(k, carAt(t));
    std::vector<UavSample> samples(team.size());
    for (int i = 0; i < team.size(); ++i) {
      samples[i].position = team.agent(i).state().head<2>();
      samples[i].command = d[i].command;
      samples[i].flown = d[i].flown;
      samples[i].fused_estimate = tracking::positionOf(d[i].fused.x);
      samples[i].own_estimate = tracking::positionOf(team.agent(i).ekf().state());
      samples[i].has_estimate = d[i].has_estimate;
      samples[i].lost = team.lost(i);
      samples[i].team_size = team.lost(i) ? 0 : team.agent(i).teamView().size();
      out.commands_within_limits = out.commands_within_limits && limits.within(d[i].flown);
    }
    metrics.add(t, carAt(t), samples);
    late.add(t, carAt(t), samples);
    fault.add(t, carAt(t), samples);
    if (observe) observe(k, t, team);
    team.fly();
  }
  out.metrics = metrics.result();
  out.late = late.result();
  out.fault = fault.result();
  return out;
}

}  // namespace standoff::cosim::test
