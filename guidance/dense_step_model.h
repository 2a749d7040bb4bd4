#pragma once
// The dense step model of the Levenberg-Marquardt driver (levenberg_marquardt.h), the reference
// of NmpcSolver::LevenbergMarquardt: the condensed Gauss-Newton system (g, H = J_r^T J_r, 2N x 2N)
// from NmpcObjective::gaussNewton, the damped step by an LDLT of (H + diag(damping)) with an
// identity row for each held control, O(N^3) per step. The model binds the objective, the
// problem and a workspace owned by the caller for one solve; it allocates nothing.
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "guidance/control_box.h"
#include "guidance/nmpc_objective.h"
#include "guidance/nmpc_problem.h"
#include "guidance/prediction_model.h"

namespace standoff::guidance {

class DenseStepModel {
 public:
  // Sized once for the horizon; outlives the solves that use it.
  struct Workspace {
    explicit Workspace(int horizon);
    Eigen::VectorXd gradient;  // 2N, ordered u_v0, u_w0, u_v1, ...: a ControlSequence's layout
    Eigen::MatrixXd hessian;
    Eigen::MatrixXd system;
    Eigen::VectorXd rhs;
    Eigen::VectorXd step;
    Eigen::VectorXd hessian_step;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
  };

  // Relinearising after an accepted step is a new gaussNewton rollout.
  static constexpr int kAcceptEvaluations = 1;

  DenseStepModel(NmpcObjective& objective, const NmpcProblem& problem, Workspace& workspace)
      : objective_(objective), problem_(problem), w_(workspace) {}

  double linearise(const ControlSequence& controls) {
    return objective_.gaussNewton(problem_, controls, w_.gradient, w_.hessian);
  }
  Eigen::Map<const ControlSequence> gradient() const {
    return Eigen::Map<const ControlSequence>(w_.gradient.data(), 2, w_.gradient.size() / 2);
  }
  double hessianDiagonal(int c, int k) const { return w_.hessian(2 * k + c, 2 * k + c); }
  void solveStep(const ControlSequence& damping, const HeldMask& held, ControlSequence& step);
  double predictedDecrease(const ControlSequence& step);
  double evaluateTrial(const ControlSequence& trial) { return objective_.cost(problem_, trial); }
  double accept(const ControlSequence& controls, double /*trial_cost*/) {
    return linearise(controls);
  }

 private:
  NmpcObjective& objective_;
  const NmpcProblem& problem_;
  Workspace& w_;
};

}  // namespace standoff::guidance
