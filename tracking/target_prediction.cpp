#include "tracking/target_prediction.h"

namespace standoff::tracking {

void predictTargetPositions(const TargetVector& x0, const TargetMatrix& F,
                            Eigen::Ref<Eigen::Matrix2Xd> positions) {
  TargetVector x = x0;
  for (Eigen::Index k = 0; k < positions.cols(); ++k) {
    if (k > 0) x = F * x;
    positions.col(k) = positionOf(x);
  }
}

std::vector<Eigen::Vector2d> predictTargetPositions(const TargetVector& x0, const TargetMatrix& F,
                                                    int horizon_steps) {
  if (horizon_steps < 0) return {};
  Eigen::Matrix2Xd buffer(2, horizon_steps + 1);
  predictTargetPositions(x0, F, buffer);
  std::vector<Eigen::Vector2d> out(buffer.cols());
  for (Eigen::Index k = 0; k < buffer.cols(); ++k) out[k] = buffer.col(k);
  return out;
}

}  // namespace standoff::tracking
