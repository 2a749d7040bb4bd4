#pragma once
// The fused tracks of one law's team at one control step, as the tracking metrics see them. Each
// UAV's prediction is its own tracker's (tracking::TargetTracker::predictPositions) applied to
// the fused track its guidance used (AgentDecision::fused): another estimator behind that seam
// is measured by the same code. The guidance law's own horizon may be shorter than the longest
// prediction horizon, so the sampler predicts into a buffer of its own.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "cosim/chase_loop.h"
#include "cosim/prediction_metrics.h"

namespace standoff::cosim {

class FusedTrackSampler {
 public:
  explicit FusedTrackSampler(double Ts);
  // tracks[i] for every UAV of the step that flies and has an estimate (the others are left as
  // they were: the metrics do not read them). tracks has one entry per UAV. No allocation.
  void fill(const LawStep& law, std::vector<FusedTrackSample>& tracks);

 private:
  std::array<int, kPredictionHorizons> horizon_steps_;
  Eigen::Matrix2Xd predicted_;  // column k: k control periods ahead; sized once
};

}  // namespace standoff::cosim
