#include "guidance/levenberg_marquardt.h"

#include <algorithm>
#include <cmath>

namespace standoff::guidance {

LevenbergMarquardt::LevenbergMarquardt(const NmpcOptions& options)
    : max_iterations_(options.max_iterations),
      tolerance_(options.tolerance),
      gradient_tolerance_(options.gradient_tolerance),
      initial_damping_(options.lm_initial_damping),
      box_(options),
      damping_floor_(1e-9 / (options.vmax * options.vmax), 1e-9 / (options.wmax * options.wmax)),
      candidate_(2, options.horizon),
      step_(2, options.horizon),
      damping_(2, options.horizon),
      held_(2, options.horizon) {}

void LevenbergMarquardt::holdAtBounds(const ControlSequence& controls,
                                      const Eigen::Map<const ControlSequence>& g) {
  for (int k = 0; k < controls.cols(); ++k) {
    for (int c = 0; c < 2; ++c) held_(c, k) = box_.holds(c, controls(c, k), g(c, k));
  }
}

double LevenbergMarquardt::scaledStepLength(const ControlSequence& controls) const {
  double largest = 0.0;
  for (int k = 0; k < controls.cols(); ++k) {
    for (int c = 0; c < 2; ++c) {
      largest = std::max(largest, std::abs(candidate_(c, k) - controls(c, k)) / box_.scale(c));
    }
  }
  return largest;
}

double LevenbergMarquardt::dampingAfterAcceptance(double damping, double actual, double predicted) {
  const double ratio = predicted > 0.0 ? actual / predicted : 1.0;
  const double t = 2.0 * ratio - 1.0;
  return std::max(damping * std::max(1.0 / 3.0, 1.0 - t * t * t), kMinDamping);
}

}  // namespace standoff::guidance
