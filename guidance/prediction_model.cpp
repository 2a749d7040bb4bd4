#include "guidance/prediction_model.h"

#include <algorithm>
#include <cmath>

namespace standoff::guidance {

PredictionModel PredictionModel::fromOptions(const NmpcOptions& options) {
  PredictionModel m;
  m.ts = options.ts;
  if (options.prediction == Prediction::ExactLag) {
    m.a_v = std::exp(-options.ts / options.tau_v);
    m.a_w = std::exp(-options.ts / options.tau_w);
  } else {
    m.a_v = 1.0 - options.ts / options.tau_v;
    m.a_w = 1.0 - options.ts / options.tau_w;
  }
  return m;
}

void predictPositions(const UavState& x0, const ControlSequence& controls, int horizon,
                      const PredictionModel& model, PositionSequence& out) {
  out.resize(2, horizon + 1);
  UavState x = x0;
  out.col(0) = x.head<2>();
  for (int k = 0; k < horizon; ++k) {
    const int j = controls.cols() == 0 ? -1 : std::min<int>(k, controls.cols() - 1);
    const Control u = j < 0 ? Control(x(kV), x(kOmega)) : Control(controls.col(j));
    x = model.step(x, u);
    out.col(k + 1) = x.head<2>();
  }
}

void predictPartnerPositions(const UavState& state, const ControlSequence& plan, int age_steps,
                             int horizon, const PredictionModel& model, const Control& no_plan,
                             PositionSequence& out) {
  out.resize(2, horizon + 1);
  const int age = std::max(0, age_steps);
  const int last = static_cast<int>(plan.cols()) - 1;
  UavState x = state;
  for (int k = 0;; ++k) {
    if (k >= age) out.col(k - age) = x.head<2>();
    if (k == age + horizon) break;
    const Control u = last < 0 ? no_plan : Control(plan.col(std::min(k + 1, last)));
    x = model.step(x, u);
  }
}

void shiftControls(ControlSequence& controls) {
  const int n = static_cast<int>(controls.cols());
  for (int k = 0; k + 1 < n; ++k) controls.col(k) = controls.col(k + 1);
}

void nominalControls(const NmpcOptions& options, ControlSequence& out) {
  out.resize(2, options.horizon);
  out.row(0).setConstant(options.v0);
  out.row(1).setConstant(options.v0 / options.rd);
}

}  // namespace standoff::guidance
