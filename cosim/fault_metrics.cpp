#include "cosim/fault_metrics.h"

#include <cmath>

namespace standoff::cosim {

ErrorWindow FaultAccumulator::Window::mean() const {
  ErrorWindow w;
  w.steps = steps;
  if (n_err) w.mean_standoff_error_m = sum_err / n_err;
  if (n_phase) w.mean_phase_error_deg = sum_phase / n_phase;
  return w;
}

FaultAccumulator::FaultAccumulator(const FaultOptions& options) : options_(options) {}

void FaultAccumulator::add(double t, const Eigen::Vector2d& target_true,
                           const std::vector<UavSample>& uavs) {
  if (options_.uav < 0 || options_.uav >= static_cast<int>(uavs.size())) return;
  if (!at_s_ && uavs[options_.uav].lost) {
    at_s_ = t;
    for (const UavSample& u : uavs) survivors_ += !u.lost;
  }
  const std::vector<double> gaps = neighbourGapErrorsDeg(target_true, uavs);
  if (at_s_) {
    if (!detected_s_) {
      bool all = true;
      for (const UavSample& u : uavs)
        if (!u.lost) all = all && u.team_size > 0 && u.team_size <= survivors_;
      if (all) detected_s_ = t - *at_s_;
    }
    if (!respace_time_s_ && !gaps.empty()) {
      double mean = 0;
      for (double e : gaps) mean += e / gaps.size();
      if (mean > options_.respace_tolerance_deg)
        within_since_.reset();
      else if (!within_since_)
        within_since_ = t;
      if (within_since_ && t - *within_since_ >= options_.respace_hold_s - 1e-9)
        respace_time_s_ = *within_since_ - *at_s_;
    }
  }
  if (t + 1e-9 < options_.warmup_s) return;
  Window& w = at_s_ ? after_ : before_;
  ++w.steps;
  for (const UavSample& u : uavs) {
    if (u.lost) continue;
    w.sum_err += std::fabs((u.position - target_true).norm() - options_.rd);
    ++w.n_err;
  }
  for (double e : gaps) {
    w.sum_phase += e;
    ++w.n_phase;
  }
}

std::optional<FaultReport> FaultAccumulator::result() const {
  if (!at_s_) return std::nullopt;
  FaultReport r;
  r.uav = options_.uav;
  r.at_s = *at_s_;
  r.survivors = survivors_;
  r.before = before_.mean();
  r.after = after_.mean();
  r.detected_s = detected_s_;
  r.respace_time_s = respace_time_s_;
  return r;
}

}  // namespace standoff::cosim
