#include "cosim/prediction_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace standoff::cosim {

std::array<int, kPredictionHorizons> predictionHorizonSteps(double Ts) {
  std::array<int, kPredictionHorizons> steps{};
  for (int j = 0; j < kPredictionHorizons; ++j) {
    const double h = kPredictionHorizonsS[j];
    const double k = Ts > 0 ? std::round(h / Ts) : 0;
    // Ts is a whole number of milliseconds (scenario validation), so a horizon it divides is
    // k * Ts to rounding error.
    steps[j] = k >= 1 && std::fabs(k * Ts - h) <= 1e-9 * h ? static_cast<int>(k) : 0;
  }
  return steps;
}

int predictionColumns(double Ts) {
  const std::array<int, kPredictionHorizons> steps = predictionHorizonSteps(Ts);
  return *std::max_element(steps.begin(), steps.end()) + 1;
}

PredictionAccumulator::PredictionAccumulator(int uavs, double Ts)
    : uavs_(uavs),
      steps_(predictionHorizonSteps(Ts)),
      slots_(predictionColumns(Ts)),
      pending_(static_cast<size_t>(slots_) * uavs * kPredictionHorizons, Eigen::Vector2d::Zero()),
      waiting_(pending_.size(), 0) {}

size_t PredictionAccumulator::entry(long step, int uav, int horizon) const {
  return (static_cast<size_t>(step % slots_) * uavs_ + uav) * kPredictionHorizons + horizon;
}

void PredictionAccumulator::beginStep(const Eigen::Vector2d& target_true) {
  ++step_;
  for (int j = 0; j < kPredictionHorizons; ++j) {
    if (steps_[j] == 0 || step_ < steps_[j]) continue;
    for (int i = 0; i < uavs_; ++i) {
      const size_t e = entry(step_ - steps_[j], i, j);
      if (!waiting_[e]) continue;
      sum2_[j] += (pending_[e] - target_true).squaredNorm();
      ++n_[j];
      waiting_[e] = 0;
    }
  }
  // This step's slot held predictions made slots_ steps ago, all scored by now (no horizon is
  // longer than slots_ - 1 steps); it is free for this step's.
  for (int i = 0; i < uavs_; ++i)
    for (int j = 0; j < kPredictionHorizons; ++j) waiting_[entry(step_, i, j)] = 0;
}

void PredictionAccumulator::keep(
    int uav, const std::array<Eigen::Vector2d, kPredictionHorizons>& predicted) {
  if (step_ < 0) throw std::logic_error("PredictionAccumulator::keep before beginStep");
  for (int j = 0; j < kPredictionHorizons; ++j) {
    if (steps_[j] == 0) continue;
    const size_t e = entry(step_, uav, j);
    pending_[e] = predicted[j];
    waiting_[e] = 1;
  }
}

std::array<std::optional<double>, kPredictionHorizons> PredictionAccumulator::rmse() const {
  std::array<std::optional<double>, kPredictionHorizons> r;
  for (int j = 0; j < kPredictionHorizons; ++j)
    if (n_[j] > 0) r[j] = std::sqrt(sum2_[j] / n_[j]);
  return r;
}

}  // namespace standoff::cosim
