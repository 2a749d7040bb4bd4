#pragma once
// The contract's metrics of every law's team, as an observer of the control loop: what a run
// reports in summary.json, and what the team tests check.
#include <vector>

#include "cosim/chase_loop.h"
#include "cosim/fault_metrics.h"
#include "cosim/fused_track_sampler.h"
#include "cosim/metrics.h"
#include "cosim/scenario.h"

namespace standoff::cosim {

// The metrics' and the fault report's options of a scenario.
inline MetricsOptions metricsOptions(const Scenario& s) {
  return {s.control.warmup_s, s.control.Ts, s.standoff.rd, s.uav.v0, s.uav.vmax, s.uav.wmax};
}
inline FaultOptions faultOptions(const Scenario& s) {
  FaultOptions fo;
  fo.uav = s.fault.uav;
  fo.warmup_s = s.control.warmup_s;
  fo.rd = s.standoff.rd;
  return fo;
}

class MetricsObserver : public ChaseObserver {
 public:
  MetricsObserver(const Scenario& s, size_t laws)
      : fault_options_(cosim::faultOptions(s)),
        sampler_(s.control.Ts),
        tracks_(laws, std::vector<FusedTrackSample>(s.uav.count)) {
    for (size_t l = 0; l < laws; ++l) {
      metrics_.emplace_back(s.uav.count, metricsOptions(s));
      faults_.emplace_back(fault_options_);
    }
  }
  void onStep(const ChaseStep& step) override {
    for (size_t l = 0; l < step.laws.size(); ++l) {
      sampler_.fill(step.laws[l], tracks_[l]);
      metrics_[l].add(step.truth.t, step.truth.position, step.laws[l].samples, tracks_[l]);
      faults_[l].add(step.truth.t, step.truth.position, step.laws[l].samples);
    }
  }
  const MetricsAccumulator& metrics(size_t l) const { return metrics_[l]; }
  const FaultAccumulator& faults(size_t l) const { return faults_[l]; }
  const FaultOptions& faultOptions() const { return fault_options_; }

 private:
  FaultOptions fault_options_;
  std::vector<MetricsAccumulator> metrics_;
  std::vector<FaultAccumulator> faults_;
  FusedTrackSampler sampler_;
  std::vector<std::vector<FusedTrackSample>> tracks_;  // by law, one per UAV; sized once
};

}  // namespace standoff::cosim
