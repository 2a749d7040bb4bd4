#pragma once
// What the loss of one UAV did to its team (summary.json, guidance.<law>.fault): the errors
// before and after the loss, how long the survivors took to notice it and to re-space. The
// definitions are the contract's (docs/contract.md).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "cosim/metrics.h"

namespace standoff::cosim {

struct FaultOptions {
  int uav = -1;  // the slot the scenario loses
  double warmup_s = 60;
  double rd = 500;
  // The survivors count as re-spaced from the first step after which their phase error stays
  // within the tolerance for hold_s.
  double respace_tolerance_deg = 10;
  double respace_hold_s = 10;
};

// Means over the control steps of one window (only those with t >= warmup_s), UAVs not lost.
struct ErrorWindow {
  std::optional<double> mean_standoff_error_m;  // nothing when no step fell in the window
  std::optional<double> mean_phase_error_deg;   // nothing when fewer than two UAVs flew
  int steps = 0;
};

struct FaultReport {
  int uav = -1;
  double at_s = 0;  // time of the first control step without the UAV
  int survivors = 0;
  ErrorWindow before, after;
  std::optional<double> detected_s;      // until every survivor assumes at most `survivors` UAVs
  std::optional<double> respace_time_s;  // until the re-spacing criterion first holds
};

class FaultAccumulator {
 public:
  explicit FaultAccumulator(const FaultOptions& options);
  void add(double t, const Eigen::Vector2d& target_true, const std::vector<UavSample>& uavs);
  // Nothing unless the UAV was lost during the run.
  std::optional<FaultReport> result() const;

 private:
  struct Window {
    double sum_err = 0, sum_phase = 0;
    long n_err = 0, n_phase = 0;
    int steps = 0;
    ErrorWindow mean() const;
  };

  FaultOptions options_;
  std::optional<double> at_s_;
  int survivors_ = 0;
  Window before_, after_;
  std::optional<double> detected_s_, respace_time_s_, within_since_;
};

}  // namespace standoff::cosim
