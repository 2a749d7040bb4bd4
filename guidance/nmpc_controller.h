#pragma once
// The decentralised NMPC of one UAV: minimises the objective of nmpc_objective.h over its own
// control sequence, with the paper's gradient iterations (eq. 53) or Levenberg-Marquardt (one
// driver, levenberg_marquardt.h, with the step of the dense system or of a Riccati recursion),
// inside the actuator box when the limits are hard. solve() does not allocate.
#include <Eigen/Core>

#include "guidance/control_box.h"
#include "guidance/dense_step_model.h"
#include "guidance/levenberg_marquardt.h"
#include "guidance/nmpc_objective.h"
#include "guidance/nmpc_options.h"
#include "guidance/nmpc_problem.h"
#include "guidance/nmpc_result.h"
#include "guidance/prediction_model.h"
#include "guidance/riccati_step_model.h"

namespace standoff::guidance {

class NmpcController {
 public:
  // Throws std::invalid_argument with NmpcOptions::validate()'s message on bad options
  // (construction is not a hot path).
  explicit NmpcController(const NmpcOptions& options);

  const NmpcOptions& options() const { return options_; }
  int horizon() const { return options_.horizon; }
  const PredictionModel& model() const { return objective_.model(); }

  // Improves `controls` (2 x N, in: warm start, out: optimum). With hard limits the warm start
  // is first projected onto the box, and every returned control lies inside it.
  NmpcResult solve(const NmpcProblem& problem, ControlSequence& controls);

  // Eq. 57: (v0, v0/rd) at every step, inside the box.
  void initialGuess(ControlSequence& controls) const;
  // Eq. 58 in place: {u1, ..., u_{N-1}, u_{N-1}}.
  static void shiftWarmStart(ControlSequence& controls) { shiftControls(controls); }
  // A partner's predicted positions k = 0..N from its message (state, plan already shifted),
  // with this controller's prediction model, in `wind`.
  void predictPartner(const UavState& partner_state, const ControlSequence& partner_shifted,
                      PositionSequence& out,
                      const Eigen::Vector2d& wind = Eigen::Vector2d::Zero()) const {
    PredictionModel in_wind = model();
    in_wind.wind = wind;
    predictPositions(partner_state, partner_shifted, options_.horizon, in_wind, out);
  }
  // The same from a message as it arrived: the partner's plan as sent (not yet shifted) and the
  // message's age in control steps, which the partner is rolled past (predictPartnerPositions;
  // with age 0 and plan of N columns, exactly the overload above on the shifted plan). A
  // partner without a plan flies (v0, 0). `wind`: the air it flies in (this aircraft's
  // estimate: the partners fly in the same air).
  void predictPartner(const UavState& partner_state, const ControlSequence& partner_plan,
                      int age_steps, PositionSequence& out,
                      const Eigen::Vector2d& wind = Eigen::Vector2d::Zero()) const {
    PredictionModel in_wind = model();
    in_wind.wind = wind;
    predictPartnerPositions(partner_state, partner_plan, age_steps, options_.horizon, in_wind,
                            Control(options_.v0, 0.0), out);
  }

  // Access for tests and diagnostics (cost, gradient, predicted trajectory).
  NmpcObjective& objective() { return objective_; }

 private:
  bool validProblem(const NmpcProblem& problem, const ControlSequence& controls) const;
  NmpcResult solveGradient(const NmpcProblem& problem, ControlSequence& controls, bool scaled);
  NmpcResult solveFrom(const NmpcProblem& problem, ControlSequence& controls);

  NmpcOptions options_;
  NmpcObjective objective_;
  ControlBox box_;
  // Workspace, sized once for the horizon.
  ControlSequence gradient_;
  ControlSequence candidate_;
  ControlSequence restart_;  // the orbit start's controls (orbit_restart)
  // Both LM solvers are one driver over two step models.
  LevenbergMarquardt levenberg_marquardt_;
  DenseStepModel::Workspace dense_;
  RiccatiStepModel::Workspace riccati_;
};

}  // namespace standoff::guidance
