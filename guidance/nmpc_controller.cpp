#include "guidance/nmpc_controller.h"

#include <algorithm>
#include <stdexcept>

namespace standoff::guidance {

namespace {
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
      box_(options),
      gradient_(2, options.horizon),
      candidate_(2, options.horizon),
      restart_(2, options.horizon),
      levenberg_marquardt_(options),
      dense_(options.horizon),
      riccati_(objective_.model(), options.horizon) {}

void NmpcController::initialGuess(ControlSequence& controls) const {
  nominalControls(options_, controls);
  box_.project(controls);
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

NmpcResult NmpcController::solve(const NmpcProblem& problem, ControlSequence& controls) {
  if (!validProblem(problem, controls)) return NmpcResult{};
  box_.project(controls);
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
    DenseStepModel model(objective_, problem, dense_);
    return levenberg_marquardt_.solve(model, controls);
  }
  if (options_.solver == NmpcSolver::Riccati) {
    RiccatiStepModel model(objective_, problem, riccati_);
    return levenberg_marquardt_.solve(model, controls);
  }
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
      scaled ? Eigen::Vector2d(options_.vmax * options_.vmax, options_.wmax * options_.wmax)
             : Eigen::Vector2d::Ones();
  result.status = SolveStatus::MaxIterations;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if (box_.projectedGradientNorm(controls, gradient_.data()) <=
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
      box_.project(candidate_);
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

}  // namespace standoff::guidance
