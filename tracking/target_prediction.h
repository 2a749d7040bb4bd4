#pragma once
// Open-loop prediction of the target over the NMPC horizon with the Singer transition F.
#include <vector>

#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::tracking {

// Fills column k of `positions` with the predicted target position F^k x0 (k = 0 .. cols-1,
// so N+1 columns give k = 0..N). Writes into the caller's buffer: no allocation.
void predictTargetPositions(const TargetVector& x0, const TargetMatrix& F,
                            Eigen::Ref<Eigen::Matrix2Xd> positions);

// Convenience form returning k = 0..horizon_steps (horizon_steps + 1 positions).
std::vector<Eigen::Vector2d> predictTargetPositions(const TargetVector& x0, const TargetMatrix& F,
                                                    int horizon_steps);

}  // namespace standoff::tracking
