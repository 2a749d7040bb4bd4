#include "guidance/nmpc_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace standoff::guidance {

namespace {
constexpr double kMaxDamping = 1e10;  // LM: beyond this the step is numerically nothing
constexpr double kMinDamping = 1e-12;
constexpr double kTinyScaledStep = 1e-13;  // a step this small (u/umax units) means converged

const NmpcOptions& validated(const NmpcOptions& options) {
  const std::string error = options.validate();
  if (!error.empty()) throw std::invalid_argument("NmpcOptions." + error);
  return options;
}
}  // namespace

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::MaxIterations:
      return "max_iterations";
    case SolveStatus::StepTooSmall:
      return "step_too_small";
    case SolveStatus::InvalidProblem:
      return "invalid_problem";
  }
  return "?";
}

NmpcController::NmpcController(const NmpcOptions& options)
    : options_(validated(options)),
      objective_(options),
      lower_(options.v0 - options.vmax, -options.wmax),
      upper_(options.v0 + options.vmax, options.wmax),
      scale_(options.vmax, options.wmax),
      gradient_(2, options.horizon),
      candidate_(2, options.horizon),
      restart_(2, options.horizon),
      gn_gradient_(2 * options.horizon),
      gn_hessian_(2 * options.horizon, 2 * options.horizon),
      system_(2 * options.horizon, 2 * options.horizon),
      rhs_(2 * options.horizon),
      step_(2 * options.horizon),
      hessian_step_(2 * options.horizon),
      ldlt_(2 * options.horizon),
      stages_(options.horizon),
      trial_stages_(options.horizon),
      riccati_(objective_.model(), options.horizon),
      held_(2, options.horizon),
      damping_(2, options.horizon),
      riccati_step_(2, options.horizon) {}

void NmpcController::initialGuess(ControlSequence& controls) const {
  nominalControls(options_, controls);
  project(controls);
}

bool NmpcController::validProblem(const NmpcProblem& problem,
                                  const ControlSequence& controls) const {
  const int n = options_.horizon;
  if (controls.cols() != n || problem.target_positions.cols() != n + 1) return false;
  for (const PartnerPrediction& partner : problem.partners) {
    if (partner.positions.cols() != n + 1) return false;
  }
  return problem.x0.allFinite() && controls.allFinite() && problem.target_positions.allFinite();
}

void NmpcController::project(ControlSequence& controls) const {
  if (!options_.hard_limits) return;
  for (int k = 0; k < controls.cols(); ++k) {
    controls.col(k) = controls.col(k).cwiseMax(lower_).cwiseMin(upper_);
  }
}

double NmpcController::projectedGradientNorm(const ControlSequence& controls,
                                             const double* gradient) const {
  double largest = 0.0;
  for (int k = 0; k < controls.cols(); ++k) {
    for (int c = 0; c < 2; ++c) {
      const double g = gradient[2 * k + c];
      const double u = controls(c, k);
      if (options_.hard_limits && ((u <= lower_(c) && g > 0.0) || (u >= upper_(c) && g < 0.0))) {
        continue;  // the bound holds this control; the gradient only pushes it outward
      }
      largest = std::max(largest, std::abs(g) * scale_(c));
    }
  }
  return largest;
}

NmpcResult NmpcController::solve(const NmpcProblem& problem, ControlSequence& controls) {
  if (!validProblem(problem, controls)) return NmpcResult{};
  project(controls);
  NmpcResult result = solveFrom(problem, controls);
  if (!options_.orbit_restart) return result;
  initialGuess(restart_);
  const NmpcResult restarted = solveFrom(problem, restart_);
  const int iterations = result.iterations + restarted.iterations;
  const int evaluations = result.cost_evaluations + restarted.cost_evaluations;
  if (restarted.cost < result.cost) {
    controls = restart_;
    const double warm_initial = result.initial_cost;
    result = restarted;
    result.initial_cost = warm_initial;  // still the cost of the caller's warm start
  }
  result.iterations = iterations;
  result.cost_evaluations = evaluations;
  return result;
}

NmpcResult NmpcController::solveFrom(const NmpcProblem& problem, ControlSequence& controls) {
  if (options_.solver == NmpcSolver::LevenbergMarquardt) {
    return solveLevenbergMarquardt(problem, controls);
  }
  if (options_.solver == NmpcSolver::Riccati) return solveRiccati(problem, controls);
  return solveGradient(problem, controls, options_.solver == NmpcSolver::ScaledGradient);
}

NmpcResult NmpcController::solveGradient(const NmpcProblem& problem, ControlSequence& controls,
                                         bool scaled) {
  NmpcResult result;
  double cost = objective_.costAndGradient(problem, controls, gradient_);
  result.initial_cost = cost;
  result.cost_evaluations = 1;
  // Eq. 53 with the step rule of equations.md: Delta starts at initial_step, shrinks by
  // step_shrink on every rejected step and stays shrunk for the rest of the solve.
  double delta = options_.initial_step;
  // The scaled variant steps in z = u/umax, i.e. du = -Delta umax^2 g (a diagonal
  // preconditioner that fixes the m/s vs rad/s conditioning).
  const Eigen::Vector2d metric =
      scaled ? Eigen::Vector2d(scale_.cwiseProduct(scale_)) : Eigen::Vector2d::Ones();
  result.status = SolveStatus::MaxIterations;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if (projectedGradientNorm(controls, gradient_.data()) <=
        options_.gradient_tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    result.iterations = iteration + 1;
    double trial_cost = cost;
    bool accepted = false;
    while (delta >= options_.min_step) {
      for (int k = 0; k < options_.horizon; ++k) {
        candidate_.col(k) = controls.col(k) - delta * metric.cwiseProduct(gradient_.col(k));
      }
      project(candidate_);
      trial_cost = objective_.cost(problem, candidate_);
      ++result.cost_evaluations;
      if (trial_cost < cost) {
        accepted = true;
        break;
      }
      delta *= options_.step_shrink;
    }
    if (!accepted) {
      result.status = SolveStatus::StepTooSmall;
      break;
    }
    const double decrease = cost - trial_cost;
    controls = candidate_;
    cost = trial_cost;
    if (decrease <= options_.tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    cost = objective_.costAndGradient(problem, controls, gradient_);
    ++result.cost_evaluations;
  }
  result.cost = cost;
  return result;
}

NmpcResult NmpcController::solveLevenbergMarquardt(const NmpcProblem& problem,
                                                   ControlSequence& controls) {
  NmpcResult result;
  const int n = 2 * options_.horizon;
  double cost = objective_.gaussNewton(problem, controls, gn_gradient_, gn_hessian_);
  result.initial_cost = cost;
  result.cost_evaluations = 1;
  double damping = options_.lm_initial_damping;
  double growth = 2.0;  // Nielsen: the damping grows faster on repeated rejections
  result.status = SolveStatus::MaxIterations;

  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if (projectedGradientNorm(controls, gn_gradient_.data()) <=
        options_.gradient_tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    result.iterations = iteration + 1;
    bool accepted = false;
    bool negligible_step = false;
    double trial_cost = cost;
    while (damping <= kMaxDamping) {
      // (H + lambda diag(H)) step = -g on the free controls; a control held by its bound
      // (gradient pushing outward) gets a zero step via an identity row.
      system_ = gn_hessian_;
      for (int i = 0; i < n; ++i) {
        const int c = i % 2;
        const double u = controls(c, i / 2);
        const double g = gn_gradient_(i);
        const bool held =
            options_.hard_limits && ((u <= lower_(c) && g > 0.0) || (u >= upper_(c) && g < 0.0));
        if (held) {
          system_.row(i).setZero();
          system_.col(i).setZero();
          system_(i, i) = 1.0;
          rhs_(i) = 0.0;
        } else {
          // Marquardt scaling, floored so that a control the cost ignores still gets damped.
          const double floor = 1e-9 / (scale_(c) * scale_(c));
          system_(i, i) += damping * std::max(gn_hessian_(i, i), floor);
          rhs_(i) = -g;
        }
      }
      ldlt_.compute(system_);
      step_ = ldlt_.solve(rhs_);
      double scaled_step = 0.0;
      for (int i = 0; i < n; ++i) {
        const int c = i % 2;
        candidate_(c, i / 2) = controls(c, i / 2) + step_(i);
      }
      project(candidate_);
      for (int i = 0; i < n; ++i) {
        const int c = i % 2;
        scaled_step =
            std::max(scaled_step, std::abs(candidate_(c, i / 2) - controls(c, i / 2)) / scale_(c));
      }
      if (scaled_step < kTinyScaledStep) {
        negligible_step = true;
        break;
      }
      trial_cost = objective_.cost(problem, candidate_);
      ++result.cost_evaluations;
      if (trial_cost < cost) {
        // Nielsen's update from the gain ratio actual / predicted decrease (of the projected
        // step under the Gauss-Newton model): shrink the damping only as far as the model earns.
        for (int i = 0; i < n; ++i) step_(i) = candidate_(i % 2, i / 2) - controls(i % 2, i / 2);
        hessian_step_.noalias() = gn_hessian_ * step_;
        const double predicted = -(gn_gradient_.dot(step_) + 0.5 * step_.dot(hessian_step_));
        const double ratio = predicted > 0.0 ? (cost - trial_cost) / predicted : 1.0;
        const double t = 2.0 * ratio - 1.0;
        damping = std::max(damping * std::max(1.0 / 3.0, 1.0 - t * t * t), kMinDamping);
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
    if (decrease <= options_.tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    cost = objective_.gaussNewton(problem, controls, gn_gradient_, gn_hessian_);
    ++result.cost_evaluations;
  }
  result.cost = cost;
  return result;
}

bool NmpcController::held(const ControlSequence& controls, const ControlSequence& gradient, int c,
                          int k) const {
  const double u = controls(c, k), g = gradient(c, k);
  return options_.hard_limits && ((u <= lower_(c) && g > 0.0) || (u >= upper_(c) && g < 0.0));
}

// Deliberately the dense LM's loop line by line (same damping rule, box handling, acceptance and
// stopping tests), so that the two differ only in how the step is computed (and in keeping the
// trial point's linearisation).
NmpcResult NmpcController::solveRiccati(const NmpcProblem& problem, ControlSequence& controls) {
  NmpcResult result;
  const int n = options_.horizon;
  double cost = objective_.stageModel(problem, controls, stages_);
  riccati_.linearise(stages_);
  result.initial_cost = cost;
  result.cost_evaluations = 1;
  double damping = options_.lm_initial_damping;
  double growth = 2.0;
  result.status = SolveStatus::MaxIterations;

  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    const ControlSequence& gradient = riccati_.gradient();
    if (projectedGradientNorm(controls, gradient.data()) <=
        options_.gradient_tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    result.iterations = iteration + 1;
    for (int k = 0; k < n; ++k) {
      for (int c = 0; c < 2; ++c) held_(c, k) = held(controls, gradient, c, k);
    }
    bool accepted = false;
    bool negligible_step = false;
    double trial_cost = cost;
    while (damping <= kMaxDamping) {
      for (int k = 0; k < n; ++k) {
        for (int c = 0; c < 2; ++c) {
          const double floor = 1e-9 / (scale_(c) * scale_(c));
          damping_(c, k) = damping * std::max(riccati_.hessianDiagonal()(c, k), floor);
        }
      }
      riccati_.solve(stages_, damping_, held_, riccati_step_);
      candidate_ = controls + riccati_step_;
      project(candidate_);
      double scaled_step = 0.0;
      for (int k = 0; k < n; ++k) {
        for (int c = 0; c < 2; ++c) {
          scaled_step =
              std::max(scaled_step, std::abs(candidate_(c, k) - controls(c, k)) / scale_(c));
        }
      }
      if (scaled_step < kTinyScaledStep) {
        negligible_step = true;
        break;
      }
      // The trial point's whole stage model, not J alone: an accepted step (most are) then
      // needs no second rollout for the next linearisation.
      trial_cost = objective_.stageModel(problem, candidate_, trial_stages_);
      ++result.cost_evaluations;
      if (trial_cost < cost) {
        riccati_step_ = candidate_ - controls;  // the projected step
        const double predicted = riccati_.predictedDecrease(stages_, riccati_step_);
        const double ratio = predicted > 0.0 ? (cost - trial_cost) / predicted : 1.0;
        const double t = 2.0 * ratio - 1.0;
        damping = std::max(damping * std::max(1.0 / 3.0, 1.0 - t * t * t), kMinDamping);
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
    if (decrease <= options_.tolerance * std::max(1.0, cost)) {
      result.status = SolveStatus::Converged;
      break;
    }
    stages_.swap(trial_stages_);
    riccati_.linearise(stages_);
  }
  result.cost = cost;
  return result;
}

}  // namespace standoff::guidance
