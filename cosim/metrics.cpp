#include "cosim/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

namespace standoff::cosim {
namespace {

// The nearest-rank 99th percentile: the smallest sample that at least 99 % of them do not
// exceed. `values` is not empty.
double percentile99(std::vector<double> values) {
  const size_t k =
      std::min(values.size() - 1, static_cast<size_t>(std::ceil(0.99 * values.size())) - 1);
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// (e^T P^-1 e) of the position error e; empty when P is not positive definite.
std::optional<double> positionNees(const Eigen::Vector2d& error, const Eigen::Matrix2d& P) {
  const Eigen::LLT<Eigen::Matrix2d> llt(P);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const double nees = error.dot(llt.solve(error));
  return std::isfinite(nees) ? std::optional<double>(nees) : std::nullopt;
}

}  // namespace

double slotGap(const Eigen::Vector2d& centre, const Eigen::Vector2d& uav,
               const Eigen::Vector2d& ccw_neighbour) {
  const Eigen::Vector2d a = uav - centre, b = ccw_neighbour - centre;
  double gap = std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x());
  gap = std::fmod(gap, 2 * M_PI);
  if (gap < 0) gap += 2 * M_PI;
  return gap;
}

std::vector<double> neighbourGapErrorsDeg(const Eigen::Vector2d& centre,
                                          const std::vector<UavSample>& uavs) {
  std::vector<int> alive;
  for (int i = 0; i < static_cast<int>(uavs.size()); ++i)
    if (!uavs[i].lost) alive.push_back(i);
  const int n = static_cast<int>(alive.size());
  std::vector<double> errors;
  if (n < 2) return errors;
  const double desired = 2 * M_PI / n;
  // For two UAVs the two gaps mirror each other; count the pair once (the paper's definition).
  const int gaps = n == 2 ? 1 : n;
  for (int k = 0; k < gaps; ++k) {
    const double gap = slotGap(centre, uavs[alive[k]].position, uavs[alive[(k + 1) % n]].position);
    errors.push_back(std::fabs(gap - desired) * 180.0 / M_PI);
  }
  return errors;
}

MetricsAccumulator::MetricsAccumulator(int uavs, const MetricsOptions& options)
    : uavs_(uavs),
      options_(options),
      uv_(uavs, 0.0),
      uw_(uavs, 0.0),
      sum_err_uav_(uavs, 0.0),
      n_err_uav_(uavs, 0),
      min_sep_(std::numeric_limits<double>::infinity()),
      sum_own2_(uavs, 0.0),
      n_own_(uavs, 0),
      predictions_(uavs, options.Ts) {}

void MetricsAccumulator::add(double t, const Eigen::Vector2d& target_true,
                             const std::vector<UavSample>& uavs) {
  static const std::vector<FusedTrackSample> kNoTracks;
  add(t, target_true, uavs, kNoTracks);
}

void MetricsAccumulator::add(double t, const Eigen::Vector2d& target_true,
                             const std::vector<UavSample>& uavs,
                             const std::vector<FusedTrackSample>& tracks) {
  if (!tracks.empty() && tracks.size() != uavs.size())
    throw std::logic_error("MetricsAccumulator::add: one fused track per UAV, or none");
  // Predictions made earlier come due whatever this step is (the warm-up's made none).
  predictions_.beginStep(target_true);
  // Separation counts from the very first step: a collision during warm-up is still a collision.
  for (int i = 0; i < uavs_; ++i)
    for (int j = i + 1; j < uavs_; ++j)
      if (!uavs[i].lost && !uavs[j].lost)
        min_sep_ = std::min(min_sep_, (uavs[i].position - uavs[j].position).norm());
  if (t + 1e-9 < options_.warmup_s) return;
  ++steps_;
  for (int i = 0; i < uavs_; ++i) {
    const UavSample& u = uavs[i];
    if (u.lost) continue;
    const double err = std::fabs((u.position - target_true).norm() - options_.rd);
    sum_err_ += err;
    sum_err2_ += err * err;
    ++n_err_;
    errors_.push_back(err);
    sum_err_uav_[i] += err;
    ++n_err_uav_[i];
    uv_[i] += std::fabs(u.flown.x() - options_.v0) * options_.Ts;
    uw_[i] += std::fabs(u.flown.y()) * options_.Ts;
    if (u.has_estimate) {
      sum_fused2_ += (u.fused_estimate - target_true).squaredNorm();
      ++n_fused_;
      sum_own2_[i] += (u.own_estimate - target_true).squaredNorm();
      ++n_own_[i];
      if (!tracks.empty()) {
        predictions_.keep(i, tracks[i].predicted);
        if (const auto nees =
                positionNees(u.fused_estimate - target_true, tracks[i].position_cov)) {
          sum_nees_ += *nees;
          ++n_nees_;
        }
      }
    }
    const bool outside = std::fabs(u.command.x() - options_.v0) > options_.vmax + 1e-9 ||
                         std::fabs(u.command.y()) > options_.wmax + 1e-9;
    violations_ += outside;
    nonconverged_ += !u.converged;
    measured_ += u.measured;
    blocked_ += u.blocked;
    ++commands_;
    solve_us_.push_back(u.solve_us);
  }
  for (double e : neighbourGapErrorsDeg(target_true, uavs)) {
    sum_phase_ += e;
    ++n_phase_;
  }
}

LawMetrics MetricsAccumulator::result() const {
  LawMetrics m;
  m.steps = steps_;
  if (n_err_ > 0) {
    m.mean_standoff_error_m = sum_err_ / n_err_;
    m.rms_standoff_error_m = std::sqrt(sum_err2_ / n_err_);
    m.max_standoff_error_m = *std::max_element(errors_.begin(), errors_.end());
    m.p99_standoff_error_m = percentile99(errors_);
    double uv = 0, uw = 0;
    for (int i = 0; i < uavs_; ++i) {
      uv += uv_[i] / uavs_;
      uw += uw_[i] / uavs_;
    }
    m.uv_consumption = uv;
    m.uw_consumption = uw;
  }
  if (n_phase_ > 0) m.mean_phase_error_deg = sum_phase_ / n_phase_;
  for (int i = 0; i < uavs_; ++i) {
    m.target_rmse_single_m.push_back(n_own_[i] ? Metric(std::sqrt(sum_own2_[i] / n_own_[i]))
                                               : std::nullopt);
    LawMetrics::PerUav u;
    u.steps = static_cast<int>(n_err_uav_[i]);
    if (n_err_uav_[i]) {
      u.mean_standoff_error_m = sum_err_uav_[i] / n_err_uav_[i];
      u.uv_consumption = uv_[i];
      u.uw_consumption = uw_[i];
    }
    m.per_uav.push_back(u);
  }
  if (std::isfinite(min_sep_)) m.min_separation_m = min_sep_;
  if (n_fused_) m.target_rmse_m = std::sqrt(sum_fused2_ / n_fused_);
  m.prediction_rmse_m = predictions_.rmse();
  if (n_nees_) m.target_nees = sum_nees_ / n_nees_;
  if (commands_) {
    m.limit_violation_frac = static_cast<double>(violations_) / commands_;
    m.nonconverged_frac = static_cast<double>(nonconverged_) / commands_;
    m.measured_frac = static_cast<double>(measured_) / commands_;
    m.blocked_frac = static_cast<double>(blocked_) / commands_;
  }
  if (!solve_us_.empty()) {
    double sum = 0;
    for (double v : solve_us_) sum += v;
    m.solve_us_mean = sum / solve_us_.size();
    m.solve_us_p99 = percentile99(solve_us_);
  }
  return m;
}

}  // namespace standoff::cosim
