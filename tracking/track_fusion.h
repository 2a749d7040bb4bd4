#pragma once
// Track-to-track fusion (paper eqs 23-24, sign corrected in equations.md section 3) and a
// consistent multi-partner fusion for teams of more than two UAVs.
#include <string>
#include <vector>

#include "tracking/types.h"

namespace standoff::tracking {

// Bar-Shalom/Campo fusion ignoring the cross-covariance (as the paper does):
//   x = x1 + P1 (P1+P2)^-1 (x2 - x1),   P = P1 - P1 (P1+P2)^-1 P1,
// solved with a Cholesky factor of P1+P2, never an explicit inverse. If P1+P2 is not
// positive definite (corrupt partner track) `own` is returned unchanged.
// Because the common process noise is ignored, fusing the same information twice makes P
// optimistic: use it once per step on fresh local tracks, which is the co-simulator's default
// for exactly one partner.
Track fuseTwoTracks(const Track& own, const Track& partner);

enum class IntersectionCriterion {
  MinimiseTrace,        // weight minimising tr P (the mean squared error bound)
  MinimiseDeterminant,  // weight minimising det P (the uncertainty volume); cheaper
};

struct FusionOptions {
  // What the covariance-intersection weight minimises. Default: trace.
  IntersectionCriterion criterion = IntersectionCriterion::MinimiseTrace;
  // Golden-section search stops when the weight bracket is narrower than this. The criterion
  // is evaluated in a basis where it costs six scalar terms, so a tight bracket is cheap.
  double weight_tolerance = 1e-7;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

// Covariance intersection of two tracks with unknown correlation:
//   P^-1 = w Pa^-1 + (1-w) Pb^-1,   x = P (w Pa^-1 xa + (1-w) Pb^-1 xb),   w in [0, 1],
// with w chosen by `options.criterion`. Consistent for ANY cross-covariance, including fusing
// the same information repeatedly. If weight_out is given it receives w. If a covariance is
// not positive definite `a` is returned unchanged (w = 1).
Track covarianceIntersection(const Track& a, const Track& b, const FusionOptions& options = {},
                             double* weight_out = nullptr);

// Fusion of one local track with several partner tracks by SEQUENTIAL covariance intersection
// (own with partner 0, the result with partner 1, ...). Each step is a valid CI, so the result
// is consistent however the tracks are correlated and however often it is re-applied (a track
// fused with itself comes back unchanged). It is not the jointly optimal n-track CI weight
// set, and the result depends mildly on the partners' order. No partners: returns own.
Track fuseTracks(const Track& own, const std::vector<Track>& partners,
                 const FusionOptions& options = {});

}  // namespace standoff::tracking
