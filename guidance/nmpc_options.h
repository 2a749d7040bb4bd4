#pragma once
// Configuration of the NMPC standoff tracker. Defaults are the DEFAULT scenario (Table 1 weights,
// hard actuator limits handled inside the solver, a horizon chosen by measured closed loop);
// paperScenario() reproduces Table 1 as printed.
#include <string>

#include "guidance/uav_model.h"
#include "options/enum_names.h"

namespace standoff::guidance {

enum class NmpcSolver {
  Paper,               // gradient iterations of eq. 53 on the raw gradient, step 0.3 shrunk by 0.8
  ScaledGradient,      // the same iterations with the step taken in u/umax units
  LevenbergMarquardt,  // Gauss-Newton/LM on the residual form, projected onto the box when hard
  // The same LM iterations (same damping, box handling and stopping rules), but each step from a
  // backward Riccati recursion over the stages instead of the dense 2N x 2N normal equations:
  // O(N) per iteration instead of O(N^3). Same optimum as LevenbergMarquardt.
  Riccati,
};

enum class Prediction {
  Euler,     // eq. 4 as printed: x + Ts f(x, u); with Ts/tau = 1.5 the lag states overshoot
  ExactLag,  // Euler kinematics, but v and omega use the exact lag: u + (v - u) e^{-Ts/tau}
};

enum class PhaseTerm {
  // Eq. 29 generalised: (|r||rp| - r^T R(-phi) rp) / rd^2. It scales with |r||rp|, so while the
  // phase is wrong it also rewards shrinking the own radius.
  Paper,
  // 1 - cos(theta_p - theta - phi): the same value on the circle, but purely angular.
  Angular,
};

// A cost-to-go beyond the horizon (issue 13): the horizon (8 s at the default N) is far shorter
// than a loop at the turn-rate bound (~31 s), so the plan cannot see the value of turning round.
enum class TerminalCost {
  None,  // the paper's terminal standoff and phase terms only
  // pt (1 - cos(psi_N - theta_N - pi/2)): the heading at the last predicted state against the
  // counter-clockwise tangent of the orbit (theta_N the UAV's bearing from the target).
  OrbitTangent,
};

// The names of the enums above, declared once: toString, the scenario keys and their parsing all
// read these tables (options/enum_names.h).
inline constexpr options::EnumName<NmpcSolver> kNmpcSolverNames[] = {
    {NmpcSolver::Paper, "paper"},
    {NmpcSolver::ScaledGradient, "scaled_gradient"},
    {NmpcSolver::LevenbergMarquardt, "lm"},
    {NmpcSolver::Riccati, "riccati"},
};
inline constexpr options::EnumName<Prediction> kPredictionNames[] = {
    {Prediction::Euler, "euler"},
    {Prediction::ExactLag, "exact_lag"},
};
inline constexpr options::EnumName<PhaseTerm> kPhaseTermNames[] = {
    {PhaseTerm::Paper, "paper"},
    {PhaseTerm::Angular, "angular"},
};
inline constexpr options::EnumName<TerminalCost> kTerminalCostNames[] = {
    {TerminalCost::None, "none"},
    {TerminalCost::OrbitTangent, "orbit_tangent"},
};
constexpr const auto& enumNames(NmpcSolver) { return kNmpcSolverNames; }
constexpr const auto& enumNames(Prediction) { return kPredictionNames; }
constexpr const auto& enumNames(PhaseTerm) { return kPhaseTermNames; }
constexpr const auto& enumNames(TerminalCost) { return kTerminalCostNames; }

// The longest horizon, the one limit of NmpcOptions::validate() and of the scenario's
// nmpc.horizon: the workspaces are sized for it at construction. 64 steps (32 s at Ts = 0.5 s)
// span a whole loop at the turn-rate bound (~31 s, issue 13); with the Riccati LM an iteration
// there costs ~11 us, with the dense LM ~0.7 ms.
inline constexpr int kMaxHorizon = 64;

struct NmpcOptions {
  // --- Timing and horizon.
  double ts = 0.5;   // sampling period Ts [s] (Table 1)
  int horizon = 16;  // N; Table 1 says 4; 16 (8 s) measured most robust under hard limits

  // --- Geometry and nominal flight (Table 1).
  double v0 = 40.0;          // nominal speed [m/s]
  double rd = 500.0;         // desired standoff distance [m]
  double rc = 30.0;          // inter-UAV safe distance [m]
  double vmax = 10.0;        // largest |u_v - v0| [m/s]
  double wmax = 0.2;         // largest |u_omega| [rad/s]
  double tau_v = 1.0 / 3.0;  // speed lag [s]
  double tau_w = 1.0 / 3.0;  // turn-rate lag [s]

  // --- Weights (Table 1; qr = pr/4, qd = pd/4 with the paper's N = 4, kept as numbers).
  double pr = 2e5;     // terminal standoff weight
  double pd = 5e6;     // terminal phase weight
  double qr = 5e4;     // stage standoff weight
  double qd = 1.25e6;  // stage phase weight (per phase term)
  double rv = 1e2;     // speed-command regularisation
  double rw = 5e1;     // turn-rate-command regularisation
  double mu_v = 1e3;   // speed-limit penalty
  double mu_w = 1e3;   // turn-rate-limit penalty
  double mu_c = 1e3;   // collision penalty
  double pt = 5e4;     // terminal orbit-tangent weight (terminal_cost = OrbitTangent)

  // --- Model and solver.
  Prediction prediction = Prediction::ExactLag;
  PhaseTerm phase_term = PhaseTerm::Angular;  // measured: Paper traps a stationary-target orbit
  NmpcSolver solver = NmpcSolver::LevenbergMarquardt;
  TerminalCost terminal_cost = TerminalCost::None;
  bool hard_limits = true;   // true: box constraints inside the solver, plan always feasible
  int max_iterations = 100;  // outer iterations per solve (each with its own step search)
  double tolerance = 1e-10;  // stop when an accepted step lowers J by less than tolerance * J
  double gradient_tolerance = 1e-9;  // stop when |proj. gradient in u/umax units|_inf < this * J
  double initial_step = 0.3;         // gradient solvers: first step size Delta (Table 1)
  double step_shrink = 0.8;          // gradient solvers: Delta <- shrink * Delta on a rejected step
  double min_step = 1e-14;           // gradient solvers: give up (StepTooSmall) below this Delta
  double lm_initial_damping = 1e-3;  // LM: first lambda, relative to diag(J^T J)
  // Also solve from the nominal orbit (eq. 57) and keep the lower optimum. The shifted warm
  // start alone can sit in a local minimum with the turn rate on its bound (a max-rate loop
  // off the circle) for many steps; a second start costs one more solve. Measured on real SUMO
  // with a 1-step link delay: mean standoff error 16.3 m without, 9.3 m with (10 routes).
  bool orbit_restart = true;

  // Table 1 as printed: N = 4, Euler prediction, the paper's phase term and gradient solver,
  // soft limits only.
  static NmpcOptions paperScenario();

  AircraftLimits limits() const { return AircraftLimits{v0, vmax, wmax, hard_limits}; }
  UavDynamics dynamics() const { return UavDynamics{tau_v, tau_w}; }
  // Empty when valid, else "field: reason".
  std::string validate() const;
};

inline const char* toString(NmpcSolver solver) { return options::enumToString(solver); }
inline const char* toString(Prediction prediction) { return options::enumToString(prediction); }
inline const char* toString(PhaseTerm phase_term) { return options::enumToString(phase_term); }
inline const char* toString(TerminalCost terminal_cost) {
  return options::enumToString(terminal_cost);
}

}  // namespace standoff::guidance
