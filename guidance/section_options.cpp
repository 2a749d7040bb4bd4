#include "guidance/section_options.h"

namespace standoff::guidance {

NmpcOptions nmpcOptions(const NmpcSection& nmpc, const UavSection& uav,
                        const StandoffSection& standoff, double Ts) {
  NmpcOptions n;
  n.ts = Ts;
  n.horizon = nmpc.horizon;
  n.v0 = uav.v0;
  n.rd = standoff.rd;
  n.rc = standoff.rc;
  n.vmax = uav.vmax;
  n.wmax = uav.wmax;
  n.tau_v = uav.tau_v;
  n.tau_w = uav.tau_w;
  n.pr = nmpc.pr;
  n.pd = nmpc.pd;
  n.qr = nmpc.stageStandoffWeight();
  n.qd = nmpc.stagePhaseWeight();
  n.rv = nmpc.rv;
  n.rw = nmpc.rw;
  n.mu_v = nmpc.mu_v;
  n.mu_w = nmpc.mu_w;
  n.mu_c = nmpc.mu_c;
  n.pt = nmpc.pt;
  n.terminal_cost = nmpc.terminal_cost;
  n.prediction = nmpc.prediction;
  n.phase_term = nmpc.phase_term;
  n.orbit_restart = nmpc.orbit_restart;
  n.solver = nmpc.solver;
  // The solver keeps the plan inside the box exactly when the aircraft cannot fly outside it.
  n.hard_limits = uav.hard_limits;
  n.max_iterations = nmpc.max_iterations;
  n.tolerance = nmpc.tolerance;
  n.initial_step = nmpc.initial_step;
  n.step_shrink = nmpc.step_shrink;
  return n;
}

LvfgOptions lvfgOptions(const LvfgSection& lvfg, const UavSection& uav,
                        const StandoffSection& standoff) {
  LvfgOptions o;
  o.vd = uav.v0;
  o.rd = standoff.rd;
  o.kv = lvfg.kv;
  o.kw = lvfg.kw;
  o.exact_heading_rate = lvfg.exact_heading_rate;
  o.heading_for_speed = lvfg.heading_for_speed;
  return o;
}

}  // namespace standoff::guidance
