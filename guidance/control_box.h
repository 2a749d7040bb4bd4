#pragma once
// The actuator box of the NMPC's controls, v in v0 -+ vmax and omega in -+wmax, and the three
// rules every solver applies at it: projection onto the box, a control held by its bound, and
// the projected-gradient norm of the stopping tests. Without hard limits the box is inert:
// nothing is projected and nothing is held.
#include <Eigen/Core>

#include "guidance/nmpc_options.h"
#include "guidance/prediction_model.h"

namespace standoff::guidance {

using HeldMask = Eigen::Array<bool, 2, Eigen::Dynamic>;  // (c, k): u_k's channel c stays

class ControlBox {
 public:
  explicit ControlBox(const NmpcOptions& options);

  // The unit of channel c in the u/umax scaling of the solvers' tests: vmax or wmax.
  double scale(int c) const { return scale_(c); }

  void project(ControlSequence& controls) const;

  // A control u of channel c at its bound with the gradient g pushing it outward stays there:
  // the bound, not the cost, decides it, so the step leaves it out.
  bool holds(int c, double u, double g) const {
    return hard_ && ((u <= lower_(c) && g > 0.0) || (u >= upper_(c) && g < 0.0));
  }

  // |projected gradient|_inf in u/umax units, the held controls left out; `gradient` is laid
  // out like `controls` (2 x N, column-major).
  double projectedGradientNorm(const ControlSequence& controls, const double* gradient) const;

 private:
  bool hard_;
  Eigen::Vector2d lower_, upper_, scale_;
};

}  // namespace standoff::guidance
