#pragma once
// The structured step model of the Levenberg-Marquardt driver (levenberg_marquardt.h),
// NmpcSolver::Riccati: the Gauss-Newton model stage by stage (NmpcObjective::stageModel), the
// gradient, diag(H) and the damped step from RiccatiStep in O(N). It solves the dense model's
// system, so both take the same steps. A trial point is evaluated with its whole stage model,
// not J alone: an accepted step (most are) then needs no second rollout to relinearise. The
// model binds the objective, the problem and a workspace owned by the caller for one solve; it
// allocates nothing.
#include "guidance/control_box.h"
#include "guidance/nmpc_objective.h"
#include "guidance/nmpc_problem.h"
#include "guidance/prediction_model.h"
#include "guidance/riccati_step.h"
#include "guidance/stage_model.h"

namespace standoff::guidance {

class RiccatiStepModel {
 public:
  // Sized once for the horizon; outlives the solves that use it.
  struct Workspace {
    Workspace(const PredictionModel& model, int horizon)
        : stages(horizon), trial_stages(horizon), riccati(model, horizon) {}
    StageModel stages;        // at the linearisation point
    StageModel trial_stages;  // at the last trial point, kept for an accepted step
    RiccatiStep riccati;
  };

  // The accepted trial's stage model is already built: relinearising needs no rollout.
  static constexpr int kAcceptEvaluations = 0;

  RiccatiStepModel(NmpcObjective& objective, const NmpcProblem& problem, Workspace& workspace)
      : objective_(objective), problem_(problem), w_(workspace) {}

  double linearise(const ControlSequence& controls) {
    const double cost = objective_.stageModel(problem_, controls, w_.stages);
    w_.riccati.linearise(w_.stages);
    return cost;
  }
  Eigen::Map<const ControlSequence> gradient() const {
    const ControlSequence& g = w_.riccati.gradient();
    return Eigen::Map<const ControlSequence>(g.data(), 2, g.cols());
  }
  double hessianDiagonal(int c, int k) const { return w_.riccati.hessianDiagonal()(c, k); }
  void solveStep(const ControlSequence& damping, const HeldMask& held, ControlSequence& step) {
    w_.riccati.solve(w_.stages, damping, held, step);
  }
  double predictedDecrease(const ControlSequence& step) const {
    return w_.riccati.predictedDecrease(w_.stages, step);
  }
  double evaluateTrial(const ControlSequence& trial) {
    return objective_.stageModel(problem_, trial, w_.trial_stages);
  }
  double accept(const ControlSequence& /*controls*/, double trial_cost) {
    w_.stages.swap(w_.trial_stages);
    w_.riccati.linearise(w_.stages);
    return trial_cost;
  }

 private:
  NmpcObjective& objective_;
  const NmpcProblem& problem_;
  Workspace& w_;
};

}  // namespace standoff::guidance
