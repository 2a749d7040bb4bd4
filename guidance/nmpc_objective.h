#pragma once
// The NMPC objective J of eqs. 25-29 and 35-38 (corrected, equations.md section 4), written once
// as a sum of weighted squared residuals 1/2 w rho^2, and the three things the solvers need from
// it: J alone, J with the adjoint gradient (eqs. 45-54 corrected), and the Gauss-Newton normal
// equations from forward sensitivities. All workspace is allocated in the constructor.
#include <array>

#include <Eigen/Core>

#include "guidance/nmpc_options.h"
#include "guidance/nmpc_problem.h"
#include "guidance/prediction_model.h"
#include "guidance/stage_model.h"

namespace standoff::guidance {

class NmpcObjective {
 public:
  using StateTrajectory = Eigen::Matrix<double, 5, Eigen::Dynamic>;  // column k = x_k, k <= N

  explicit NmpcObjective(const NmpcOptions& options);

  int horizon() const { return horizon_; }
  const PredictionModel& model() const { return model_; }

  // J(U). Also leaves the predicted trajectory in trajectory().
  double cost(const NmpcProblem& problem, const ControlSequence& controls);
  // J(U) and dJ/dU (2 x N) by the adjoint (costate) backward pass.
  double costAndGradient(const NmpcProblem& problem, const ControlSequence& controls,
                         ControlSequence& gradient);
  // J(U), gradient g = J_r^T r (2N, ordered u_v0, u_w0, u_v1, ...) and H = J_r^T J_r (2N x 2N)
  // from forward sensitivities dx_k/dU. g equals the adjoint gradient.
  double gaussNewton(const NmpcProblem& problem, const ControlSequence& controls,
                     Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian);
  // J(U) and the same Gauss-Newton model left stage by stage (stage_model.h), in O(N); `stages`
  // must be sized for this horizon.
  double stageModel(const NmpcProblem& problem, const ControlSequence& controls,
                    StageModel& stages);

  const StateTrajectory& trajectory() const { return trajectory_; }

 private:
  void rollout(const NmpcProblem& problem, const ControlSequence& controls);
  // Cost of the position-dependent terms at step k, and their gradient wrt (x_k, y_k) and
  // Gauss-Newton curvature (2x2) when the pointers are non-null.
  double positionTerms(const NmpcProblem& problem, int k, Eigen::Vector2d* gradient,
                       Eigen::Matrix2d* curvature) const;
  // Cost of the terminal cost-to-go at x_N (NmpcOptions::terminal_cost; 0 without one), with its
  // gradient (added) and Gauss-Newton curvature (added) over the whole state when non-null.
  double terminalTerms(const NmpcProblem& problem, Eigen::Matrix<double, 5, 1>* gradient,
                       Eigen::Matrix<double, 5, 5>* curvature) const;
  // Cost of the control terms of u_k, with gradient and diagonal curvature when non-null.
  double controlTerms(const Control& u, Eigen::Vector2d* gradient,
                      Eigen::Vector2d* curvature) const;

  // cos/sin of each partner's desired phase offset, computed once per evaluation for the first
  // kCachedPartners partners (the rest compute theirs on the fly); avoids trig in the k loop.
  static constexpr int kCachedPartners = 8;
  void cachePartnerRotations(const NmpcProblem& problem);
  Eigen::Vector2d partnerRotation(const NmpcProblem& problem, size_t index) const;

  NmpcOptions options_;
  std::array<Eigen::Vector2d, kCachedPartners> partner_rotation_;
  PredictionModel model_;
  int horizon_;
  StateTrajectory trajectory_;
  StateTrajectory costate_;
  Eigen::MatrixXd sensitivity_;                               // 5 x 2N: dx_k/dU for the current k
  Eigen::Matrix<double, 2, Eigen::Dynamic> heading_cos_sin_;  // (cos psi_k, sin psi_k), k < N
};

}  // namespace standoff::guidance
