#pragma once
// The box-constrained Levenberg-Marquardt iterations of the NMPC, written once for both LM
// solvers (NmpcSolver::LevenbergMarquardt and ::Riccati, in the style of Ceres'
// tiny_solver.h): Nielsen's damping update from the gain ratio, damping growth on rejection,
// the projected-gradient, negligible-step and relative-decrease stopping tests, StepTooSmall
// past kMaxDamping, and the controls held by their bounds. How the damped step is computed is
// the step model's (dense_step_model.h, riccati_step_model.h), so a fix to the loop reaches
// both solvers.
//
// A step model M is a template argument, not a virtual interface, so that the loop's calls
// inline and a solve stays allocation-free. It provides:
//   double linearise(const ControlSequence& u);
//       J(u), and the Gauss-Newton model built at u.
//   Eigen::Map<const ControlSequence> gradient() const;   g = dJ/dU at the linearisation
//   double hessianDiagonal(int c, int k) const;            H's diagonal there (u_k, channel c)
//   void solveStep(const ControlSequence& damping, const HeldMask& held, ControlSequence& step);
//       s minimising g^T s + 1/2 s^T (H + diag(damping)) s over the free controls, s = 0 on
//       the held ones.
//   double predictedDecrease(const ControlSequence& step);  -(g^T s + 1/2 s^T H s)
//   double evaluateTrial(const ControlSequence& trial);     J(trial)
//   double accept(const ControlSequence& u, double trial_cost);
//       The model at u, the trial evaluateTrial() just evaluated and the driver accepted, and
//       J there.
//   static constexpr int kAcceptEvaluations;  the rollouts accept() costs (counted in the result)
#include <algorithm>

#include <Eigen/Core>

#include "guidance/control_box.h"
#include "guidance/nmpc_options.h"
#include "guidance/nmpc_result.h"
#include "guidance/prediction_model.h"

namespace standoff::guidance {

class LevenbergMarquardt {
 public:
  static constexpr double kMaxDamping = 1e10;  // beyond this the step is numerically nothing
  static constexpr double kMinDamping = 1e-12;
  static constexpr double kTinyScaledStep = 1e-13;  // a step this small (u/umax) means converged

  // Workspace sized for options.horizon; options must be valid (NmpcController checks).
  explicit LevenbergMarquardt(const NmpcOptions& options);

  // Improves `controls` (2 x N, inside the box when the limits are hard) with the steps of
  // `model`. Allocates nothing.
  template <typename StepModel>
  NmpcResult solve(StepModel& model, ControlSequence& controls);

 private:
  void holdAtBounds(const ControlSequence& controls, const Eigen::Map<const ControlSequence>& g);
  // max |candidate - controls| in u/umax units.
  double scaledStepLength(const ControlSequence& controls) const;
  // Nielsen's update from the gain ratio actual / predicted decrease: the damping shrinks only
  // as far as the model earns.
  static double dampingAfterAcceptance(double damping, double actual, double predicted);

  int max_iterations_;
  double tolerance_;
  double gradient_tolerance_;
  double initial_damping_;
  ControlBox box_;
  // Marquardt's scaling diag(H) is floored per channel so that a control the cost ignores still
  // gets damped.
  Eigen::Vector2d damping_floor_;
  ControlSequence candidate_;
  ControlSequence step_;
  ControlSequence damping_;  // per control: damping * max(H_ii, floor)
  HeldMask held_;
};

template <typename StepModel>
NmpcResult LevenbergMarquardt::solve(StepModel& model, ControlSequence& controls) {
  NmpcResult result;
  const int n = static_cast<int>(controls.cols());
  double cost = model.linearise(controls);
  result.initial_cost = cost;
  result.cost_evaluations = 1;
  double damping = initial_damping_;
  double growth = 2.0;  // Nielsen: the damping grows faster on repeated rejections
  result.status = SolveStatus::MaxIterations;

  for (int iteration = 0; iteration < max_iterations_; ++iteration) {
    const Eigen::Map<const ControlSequence> gradient = model.gradient();
    if (box_.projectedGradientNorm(controls, gradient.data()) <=
        gradient_tolerance_ * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    result.iterations = iteration + 1;
    holdAtBounds(controls, gradient);
    bool accepted = false;
    bool negligible_step = false;
    double trial_cost = cost;
    while (damping <= kMaxDamping) {
      for (int k = 0; k < n; ++k) {
        for (int c = 0; c < 2; ++c) {
          damping_(c, k) = damping * std::max(model.hessianDiagonal(c, k), damping_floor_(c));
        }
      }
      model.solveStep(damping_, held_, step_);
      candidate_ = controls + step_;
      box_.project(candidate_);
      if (scaledStepLength(controls) < kTinyScaledStep) {
        negligible_step = true;
        break;
      }
      trial_cost = model.evaluateTrial(candidate_);
      ++result.cost_evaluations;
      if (trial_cost < cost) {
        step_ = candidate_ - controls;  // the projected step, whose decrease the model predicts
        damping =
            dampingAfterAcceptance(damping, cost - trial_cost, model.predictedDecrease(step_));
        growth = 2.0;
        accepted = true;
        break;
      }
      damping *= growth;
      growth *= 2.0;
    }
    if (negligible_step) {
      result.status = SolveStatus::Converged;
      break;
    }
    if (!accepted) {
      result.status = SolveStatus::StepTooSmall;
      break;
    }
    const double decrease = cost - trial_cost;
    controls = candidate_;
    cost = trial_cost;
    if (decrease <= tolerance_ * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    cost = model.accept(controls, cost);
    result.cost_evaluations += StepModel::kAcceptEvaluations;
  }
  result.cost = cost;
  return result;
}

}  // namespace standoff::guidance
