#pragma once
// The team tests fly the shipped control loop (cosim/chase_loop.h) without SUMO: a scripted car
// that drives a known path is the traffic source, and the metrics are observers, as in a run.
#include <functional>
#include <optional>
#include <vector>

#include "cosim/chase_loop.h"
#include "cosim/fault_metrics.h"
#include "cosim/metrics.h"
#include "cosim/metrics_observer.h"
#include "cosim/placement.h"
#include "cosim/team.h"

namespace standoff::cosim::test {

// A car that drives east at 10 m/s, stops for 20 s, turns north and drives on.
inline Eigen::Vector2d carAt(double t) {
  if (t < 100) return {10 * t, 0};
  if (t < 120) return {1000, 0};
  return {1000, 10 * (t - 120)};
}

// carAt as a traffic source; time advances as an exact step count, like the loop's.
class ScriptedCar : public TrafficSource {
 public:
  explicit ScriptedCar(double Ts) : Ts_(Ts) {}
  void start() override { evaluate(); }
  const TargetTruth& advance(double) override {
    ++step_;
    evaluate();
    return truth_;
  }
  const TargetTruth& current() const override { return truth_; }
  DriveEnd driveEnd() const override { return DriveEnd::Running; }
  std::string sourceName() const override { return "scripted"; }
  std::string targetId() const override { return "car"; }
  double routeLengthM() const override { return 0; }

 private:
  void evaluate() {
    const double t = step_ * Ts_;
    truth_.t = t;
    truth_.position = carAt(t);
    truth_.velocity = (carAt(t + 1e-3) - carAt(t)) / 1e-3;
    truth_.speed_mps = truth_.velocity.norm();
    if (truth_.speed_mps > 1e-6)
      truth_.heading_rad = std::atan2(truth_.velocity.y(), truth_.velocity.x());
  }
  double Ts_;
  long step_ = 0;
  TargetTruth truth_;
};

struct Outcome {
  LawMetrics metrics;                // the contract's metrics, warm-up 120 s
  LawMetrics late;                   // the same over t >= late_from_s only
  std::optional<FaultReport> fault;  // when the scenario's fault happened
  bool commands_within_limits = true;
};

// Called after every control step's decisions, before the team flies.
using StepObserver = std::function<void(int step, double t, const Team& team)>;

// A run's metrics (the shipped MetricsObserver), plus what the tests look at, as observers of the
// loop.
class OutcomeObserver : public ChaseObserver {
 public:
  OutcomeObserver(const Scenario& s, double late_from_s, StepObserver observe)
      : metrics_(s, 1),
        late_(s.uav.count, lateOptions(s, late_from_s)),
        limits_{s.uav.v0, s.uav.vmax, s.uav.wmax, true},
        observe_(std::move(observe)) {}
  void onStep(const ChaseStep& step) override {
    const LawStep& law = step.laws.front();
    for (const AgentDecision& d : law.decisions) within_ = within_ && limits_.within(d.flown);
    metrics_.onStep(step);
    late_.add(step.truth.t, step.truth.position, law.samples);
    if (observe_) observe_(step.step, step.truth.t, law.team);
  }
  Outcome outcome() const {
    return {metrics_.metrics(0).result(), late_.result(), metrics_.faults(0).result(), within_};
  }

 private:
  static MetricsOptions lateOptions(const Scenario& s, double late_from_s) {
    MetricsOptions o = metricsOptions(s);
    o.warmup_s = late_from_s;
    return o;
  }
  MetricsObserver metrics_;
  MetricsAccumulator late_;
  guidance::AircraftLimits limits_;
  StepObserver observe_;
  bool within_ = true;
};

inline Outcome fly(Law law, Scenario s, double duration, uint64_t seed = 3,
                   double late_from_s = 1e9, const StepObserver& observe = {}) {
  s.control.warmup_s = 120;
  ScriptedCar car(s.control.Ts);
  car.start();
  std::vector<Team> teams;
  teams.emplace_back(s, law, initialPlacement(carAt(0), s, seed), seed);
  OutcomeObserver outcome(s, late_from_s, observe);
  runChaseLoop(car, teams, ChaseLoopOptions{s.control.Ts, duration, {}}, {&outcome});
  return outcome.outcome();
}

}  // namespace standoff::cosim::test
