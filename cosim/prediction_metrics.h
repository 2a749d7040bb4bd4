#pragma once
// prediction_rmse_m: how well the fused track foresees the target. A prediction made at control
// step n for h seconds ahead waits in a ring buffer until step n + h / Ts brings the truth it is
// scored against; a prediction that the run's end overtakes is never scored.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace standoff::cosim {

inline constexpr int kPredictionHorizons = 3;
// The horizons of prediction_rmse_m, s; summary.json keys them "2", "4", "8".
inline constexpr std::array<double, kPredictionHorizons> kPredictionHorizonsS = {2, 4, 8};

// The control periods of each horizon at period Ts; 0 when Ts does not divide the horizon (its
// truth would fall between control steps, so that horizon is not scored).
std::array<int, kPredictionHorizons> predictionHorizonSteps(double Ts);
// Columns a prediction buffer needs for the longest scored horizon: column k is k periods
// ahead, column 0 the estimate itself.
int predictionColumns(double Ts);

// One UAV's fused track (the one its guidance used) at one control step, beside its UavSample.
struct FusedTrackSample {
  Eigen::Matrix2d position_cov = Eigen::Matrix2d::Identity();  // P's (x, y) block
  // The target position the track predicts at each horizon; unused where the horizon has 0 steps.
  std::array<Eigen::Vector2d, kPredictionHorizons> predicted = {
      Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

class PredictionAccumulator {
 public:
  PredictionAccumulator(int uavs, double Ts);
  // Once per control step, in order: scores the predictions that come due at this step against
  // the target's true position. Call before keep() of the same step.
  void beginStep(const Eigen::Vector2d& target_true);
  // Keeps UAV uav's predictions of this step until their truths arrive. No allocation.
  void keep(int uav, const std::array<Eigen::Vector2d, kPredictionHorizons>& predicted);
  // Per horizon, the RMS distance of the scored predictions from the truth; empty when none
  // was scored (or Ts does not divide the horizon).
  std::array<std::optional<double>, kPredictionHorizons> rmse() const;

 private:
  size_t entry(long step, int uav, int horizon) const;

  int uavs_;
  std::array<int, kPredictionHorizons> steps_;
  long slots_;      // ring length: the longest horizon's steps + 1
  long step_ = -1;  // the current control step, counted by beginStep()
  // By (step mod slots_, uav, horizon): a prediction waiting for its truth, where waiting_.
  std::vector<Eigen::Vector2d> pending_;
  std::vector<char> waiting_;
  std::array<double, kPredictionHorizons> sum2_ = {0, 0, 0};
  std::array<long, kPredictionHorizons> n_ = {0, 0, 0};
};

}  // namespace standoff::cosim
