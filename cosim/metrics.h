#pragma once
// The run's figures of merit, per guidance law, exactly as defined in design/contract.md:
// over control steps with t >= warmup_s, all UAVs pooled (min separation: the whole run).
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "cosim/prediction_metrics.h"

namespace standoff::cosim {

// One UAV at one control step, as the metrics see it.
struct UavSample {
  // Zero-initialised: Eigen leaves fixed-size vectors uninitialised otherwise.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  // The law's own (u_v, u_omega), before saturation.
  Eigen::Vector2d command = Eigen::Vector2d::Zero();
  Eigen::Vector2d flown = Eigen::Vector2d::Zero();           // what the aircraft flew
  Eigen::Vector2d fused_estimate = Eigen::Vector2d::Zero();  // target position the guidance used
  Eigen::Vector2d own_estimate = Eigen::Vector2d::Zero();    // the UAV's own EKF, before fusion
  bool has_estimate = false;
  double solve_us = 0;
  bool lost = false;
  int team_size = 0;      // the team size the UAV's guidance assumed (0 = unknown)
  bool converged = true;  // the guidance computation ended converged (LVFG always)
  bool measured = false;  // its radar's look at this step returned the car
  bool blocked = false;   // a building stood in that look's line of sight
};

struct MetricsOptions {
  double warmup_s = 60;
  double Ts = 0.5;
  double rd = 500;
  double v0 = 40, vmax = 10, wmax = 0.2;
};

// A figure that has nothing to be computed from (no step after the warm-up, no estimate, fewer
// than two UAVs flying) is empty, and summary.json writes it as null: a 0 would read as perfect.
using Metric = std::optional<double>;

struct LawMetrics {
  Metric mean_standoff_error_m, rms_standoff_error_m, mean_phase_error_deg;
  // The worst standoff error, and its 99th percentile (the rule of solve_us_p99).
  Metric max_standoff_error_m, p99_standoff_error_m;
  Metric uv_consumption, uw_consumption;  // empty when no UAV flew a step after the warm-up
  Metric min_separation_m;                // empty when two UAVs never flew at the same step
  Metric target_rmse_m;
  std::vector<Metric> target_rmse_single_m;
  // By kPredictionHorizonsS: the fused track's predicted position vs the truth h seconds later.
  std::array<Metric, kPredictionHorizons> prediction_rmse_m;
  Metric target_nees;  // mean position NEES (dimension 2) of the fused track
  Metric limit_violation_frac;
  Metric nonconverged_frac;  // share of guidance computations that did not converge
  Metric measured_frac;      // share of the radar looks that returned the car
  Metric blocked_frac;       // share of the radar looks that a building blocked
  Metric solve_us_mean, solve_us_p99;
  int steps = 0;
  // Per UAV, in slot order (the pooled figures above average these).
  struct PerUav {
    Metric mean_standoff_error_m;
    Metric uv_consumption, uw_consumption;
    int steps = 0;  // steps after warm-up in which it flew (not lost)
  };
  std::vector<PerUav> per_uav;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(int uavs, const MetricsOptions& options);
  // Once per control step, in order. `tracks` (one per UAV, beside `uavs`) feed the fused-track
  // figures (prediction_rmse_m, target_nees); without them those stay empty.
  void add(double t, const Eigen::Vector2d& target_true, const std::vector<UavSample>& uavs,
           const std::vector<FusedTrackSample>& tracks);
  void add(double t, const Eigen::Vector2d& target_true, const std::vector<UavSample>& uavs);
  LawMetrics result() const;

 private:
  int uavs_;
  MetricsOptions options_;
  int steps_ = 0;
  double sum_err_ = 0, sum_err2_ = 0;
  long n_err_ = 0;
  double sum_phase_ = 0;
  long n_phase_ = 0;
  std::vector<double> uv_, uw_;
  std::vector<double> errors_;  // every standoff error sample, for the max and p99
  std::vector<double> sum_err_uav_;
  std::vector<long> n_err_uav_;
  double min_sep_;
  double sum_fused2_ = 0;
  long n_fused_ = 0;
  std::vector<double> sum_own2_;
  std::vector<long> n_own_;
  PredictionAccumulator predictions_;
  double sum_nees_ = 0;
  long n_nees_ = 0;
  long violations_ = 0, commands_ = 0, nonconverged_ = 0, measured_ = 0, blocked_ = 0;
  std::vector<double> solve_us_;
};

// Phase gap of UAV i to its counter-clockwise slot neighbour i+1, in [0, 2pi), measured around
// the given centre. Slots are fixed at the start: UAVs are numbered counter-clockwise.
double slotGap(const Eigen::Vector2d& centre, const Eigen::Vector2d& uav,
               const Eigen::Vector2d& ccw_neighbour);

// The phase errors |gap - 2pi/n| of one step, in degrees, over the neighbour gaps of the n UAVs
// not lost (in slot order; a pair counts once); empty when fewer than two are left.
std::vector<double> neighbourGapErrorsDeg(const Eigen::Vector2d& centre,
                                          const std::vector<UavSample>& uavs);

}  // namespace standoff::cosim
