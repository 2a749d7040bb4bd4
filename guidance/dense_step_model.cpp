#include "guidance/dense_step_model.h"

namespace standoff::guidance {

DenseStepModel::Workspace::Workspace(int horizon)
    : gradient(2 * horizon),
      hessian(2 * horizon, 2 * horizon),
      system(2 * horizon, 2 * horizon),
      rhs(2 * horizon),
      step(2 * horizon),
      hessian_step(2 * horizon),
      ldlt(2 * horizon) {}

void DenseStepModel::solveStep(const ControlSequence& damping, const HeldMask& held,
                               ControlSequence& step) {
  const int n = static_cast<int>(w_.gradient.size());
  w_.system = w_.hessian;
  for (int i = 0; i < n; ++i) {
    const int c = i % 2, k = i / 2;
    if (held(c, k)) {
      // The identity row gives the held control a zero step and decouples it from the rest.
      w_.system.row(i).setZero();
      w_.system.col(i).setZero();
      w_.system(i, i) = 1.0;
      w_.rhs(i) = 0.0;
    } else {
      w_.system(i, i) += damping(c, k);
      w_.rhs(i) = -w_.gradient(i);
    }
  }
  w_.ldlt.compute(w_.system);
  w_.step = w_.ldlt.solve(w_.rhs);
  step = Eigen::Map<const ControlSequence>(w_.step.data(), 2, n / 2);
}

double DenseStepModel::predictedDecrease(const ControlSequence& step) {
  w_.step = Eigen::Map<const Eigen::VectorXd>(step.data(), step.size());
  w_.hessian_step.noalias() = w_.hessian * w_.step;
  return -(w_.gradient.dot(w_.step) + 0.5 * w_.step.dot(w_.hessian_step));
}

}  // namespace standoff::guidance
