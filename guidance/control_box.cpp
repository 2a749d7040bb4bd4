#include "guidance/control_box.h"

#include <algorithm>
#include <cmath>

namespace standoff::guidance {

ControlBox::ControlBox(const NmpcOptions& options)
    : hard_(options.hard_limits),
      lower_(options.v0 - options.vmax, -options.wmax),
      upper_(options.v0 + options.vmax, options.wmax),
      scale_(options.vmax, options.wmax) {}

void ControlBox::project(ControlSequence& controls) const {
  if (!hard_) return;
  for (int k = 0; k < controls.cols(); ++k) {
    controls.col(k) = controls.col(k).cwiseMax(lower_).cwiseMin(upper_);
  }
}

double ControlBox::projectedGradientNorm(const ControlSequence& controls,
                                         const double* gradient) const {
  double largest = 0.0;
  for (int k = 0; k < controls.cols(); ++k) {
    for (int c = 0; c < 2; ++c) {
      const double g = gradient[2 * k + c];
      if (holds(c, controls(c, k), g)) continue;  // the gradient only pushes it outward
      largest = std::max(largest, std::abs(g) * scale_(c));
    }
  }
  return largest;
}

}  // namespace standoff::guidance
