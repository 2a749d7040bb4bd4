#pragma once
// The Levenberg-Marquardt step of the NMPC from its stage structure (stage_model.h), in O(N):
// the linearised dynamics dx_{k+1} = A_k dx_k + B du_k (dx_0 = 0) turn the Gauss-Newton model
// into an LQ problem, solved by a backward Riccati recursion and a forward rollout instead of
// factorising the dense 2N x 2N normal equations. It solves exactly the dense LM's system
// (H + damping) s = -g on the free controls with s = 0 on the held ones, so both LMs take the
// same steps. Fixed-size 5x5 / 2x5 blocks; all workspace sized at construction.
#include <Eigen/Core>

#include "guidance/control_box.h"
#include "guidance/prediction_model.h"
#include "guidance/stage_model.h"

namespace standoff::guidance {

class RiccatiStep {
 public:
  using HeldMask = guidance::HeldMask;  // (c, k): u_k's channel c stays (control_box.h)

  RiccatiStep(const PredictionModel& model, int horizon);

  // At a new linearisation point: the gradient g = dJ/dU (the adjoint pass, equal to the dense
  // g) and the diagonal of the condensed H = J_r^T J_r (for Marquardt's scaling), both 2 x N.
  void linearise(const StageModel& stages);
  const ControlSequence& gradient() const { return gradient_; }
  const ControlSequence& hessianDiagonal() const { return hessian_diagonal_; }

  // s minimising g^T s + 1/2 s^T (H + diag(damping)) s over the controls not held, s = 0 on the
  // held ones; `damping` (2 x N) is added to H's diagonal. Uses the gradient of linearise().
  void solve(const StageModel& stages, const ControlSequence& damping, const HeldMask& held,
             ControlSequence& step);

  // -(g^T s + 1/2 s^T H s): the decrease the undamped Gauss-Newton model predicts for step s.
  double predictedDecrease(const StageModel& stages, const ControlSequence& step) const;

 private:
  PredictionModel model_;
  int horizon_;
  ControlSequence gradient_;
  ControlSequence hessian_diagonal_;
  // Feedback du_k = K_k dx_k + d_k of the backward pass, read by the forward pass.
  Eigen::Matrix<double, 2, Eigen::Dynamic> feedforward_;
  Eigen::Matrix<double, 10, Eigen::Dynamic> gains_;  // column k: K_k (2x5), column-major
};

}  // namespace standoff::guidance
