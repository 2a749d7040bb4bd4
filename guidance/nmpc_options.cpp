#include "guidance/nmpc_options.h"

#include <cmath>

namespace standoff::guidance {

NmpcOptions NmpcOptions::paperScenario() {
  NmpcOptions o;
  o.horizon = 4;
  o.prediction = Prediction::Euler;
  o.phase_term = PhaseTerm::Paper;
  o.solver = NmpcSolver::Paper;
  o.hard_limits = false;
  o.orbit_restart = false;  // the paper warm-starts only
  return o;
}

namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

std::string NmpcOptions::validate() const {
  if (!positive(ts)) return "ts: must be > 0";
  if (horizon < 1 || horizon > kMaxHorizon)
    return "horizon: must be in [1, " + std::to_string(kMaxHorizon) + "]";
  if (!positive(v0)) return "v0: must be > 0";
  if (!positive(rd)) return "rd: must be > 0";
  if (!positive(rc)) return "rc: must be > 0";
  if (!positive(vmax) || !(vmax < v0)) return "vmax: must be in (0, v0)";
  if (!positive(wmax)) return "wmax: must be > 0";
  if (!positive(tau_v)) return "tau_v: must be > 0";
  if (!positive(tau_w)) return "tau_w: must be > 0";
  if (!nonNegative(pr)) return "pr: must be >= 0";
  if (!nonNegative(pd)) return "pd: must be >= 0";
  if (!nonNegative(qr)) return "qr: must be >= 0";
  if (!nonNegative(qd)) return "qd: must be >= 0";
  if (!nonNegative(rv)) return "rv: must be >= 0";
  if (!nonNegative(rw)) return "rw: must be >= 0";
  if (!nonNegative(mu_v)) return "mu_v: must be >= 0";
  if (!nonNegative(mu_w)) return "mu_w: must be >= 0";
  if (!nonNegative(mu_c)) return "mu_c: must be >= 0";
  if (max_iterations < 1) return "max_iterations: must be >= 1";
  if (!nonNegative(tolerance)) return "tolerance: must be >= 0";
  if (!nonNegative(gradient_tolerance)) return "gradient_tolerance: must be >= 0";
  if (!positive(initial_step)) return "initial_step: must be > 0";
  if (!(step_shrink > 0.0 && step_shrink < 1.0)) return "step_shrink: must be in (0, 1)";
  if (!positive(min_step)) return "min_step: must be > 0";
  if (!positive(lm_initial_damping)) return "lm_initial_damping: must be > 0";
  return {};
}

}  // namespace standoff::guidance
