#pragma once
// The scenario sections the guidance reads (uav, standoff, nmpc, lvfg), each with its keys
// declared once (options/option_keys.h). NmpcOptions and LvfgOptions do not map onto one section
// each (both also take the speed and the standoff distance, NMPC the period and the limits): they
// are built from these in one place, cosim's agentConfig().
#include <string>
#include <vector>

#include "guidance/dryden.h"
#include "guidance/nmpc_options.h"
#include "guidance/wind.h"
#include "options/option_keys.h"

namespace standoff::guidance {

// The team and its aircraft (Table 1).
struct UavSection {
  static constexpr const char* kSection = "uav";
  int count = 2;
  double v0 = 40;     // nominal and LVFG desired speed, m/s
  double vmax = 10;   // |u_v - v0| <= vmax, m/s
  double wmax = 0.2;  // |u_omega| <= wmax, rad/s
  double tau_v = 1.0 / 3.0;
  double tau_w = 1.0 / 3.0;
  bool hard_limits = true;  // the aircraft saturates its commands (false: the paper's soft limits)
  int truth_substeps = 10;  // RK4 sub-steps per Ts for the flown aircraft
  // Flight altitude above the ground, m: sets the Dryden turbulence's scales (guidance/dryden.h).
  // 150 m: a small UAV's usual ceiling is 120-150 m, inside Dryden's low-altitude model.
  double altitude_m = 150;

  static const std::vector<options::Key<UavSection>>& keys() {
    using S = UavSection;
    using options::leftOpen;
    static const std::vector<options::Key<S>> k = {
        {"count", &S::count, options::closed(2, 16), "team size"},
        {"v0", &S::v0, leftOpen(0, 500), "nominal speed, m/s"},
        {"vmax", &S::vmax, leftOpen(0, 500), "|u_v - v0| limit, m/s; below uav.v0"},
        {"wmax", &S::wmax, leftOpen(0, 10), "|u_omega| limit, rad/s"},
        {"tau_v", &S::tau_v, leftOpen(0, 100),
         "speed lag, s; >= control.Ts / (2 uav.truth_substeps) (RK4 stability)"},
        {"tau_w", &S::tau_w, leftOpen(0, 100),
         "turn-rate lag, s; >= control.Ts / (2 uav.truth_substeps) (RK4 stability)"},
        {"hard_limits", &S::hard_limits, "the aircraft saturates commands"},
        {"truth_substeps", &S::truth_substeps, options::closed(1, 1000),
         "RK4 sub-steps per control.Ts for the flown aircraft"},
        {"altitude_m", &S::altitude_m, options::closed(kDrydenMinAltitudeM, kDrydenMaxAltitudeM),
         "flight altitude above the ground, m (Dryden's low-altitude model: 10-1000 ft)"},
    };
    return k;
  }
  void validate() const {
    options::checkRanges(*this);
    // The aircraft flies at v0 + u_v with |u_v| <= vmax: vmax >= v0 would allow zero or negative
    // airspeed, which the dynamics and the guidance laws cannot represent.
    if (vmax >= v0)
      throw options::OptionError("'uav.vmax' = " + options::formatNumber(vmax) +
                                 " must be below uav.v0 = " + options::formatNumber(v0) +
                                 " (the aircraft would fly at zero or negative speed)");
  }
};

// The standoff geometry (Table 1).
struct StandoffSection {
  static constexpr const char* kSection = "standoff";
  double rd = 500;  // desired standoff distance, m
  double rc = 30;   // collision radius, m

  static const std::vector<options::Key<StandoffSection>>& keys() {
    using S = StandoffSection;
    static const std::vector<options::Key<S>> k = {
        {"rd", &S::rd, options::leftOpen(0, 1e5), "desired standoff distance, m"},
        {"rc", &S::rc, options::leftOpen(0, 1e4), "collision radius, m"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// The NMPC (Table 1 weights; qr, qd < 0 mean the paper's pr/N, pd/N).
struct NmpcSection {
  static constexpr const char* kSection = "nmpc";
  int horizon = 16;
  NmpcSolver solver = NmpcSolver::Riccati;
  Prediction prediction = Prediction::ExactLag;
  PhaseTerm phase_term = PhaseTerm::Angular;
  bool orbit_restart = true;
  // The cost-to-go and the standoff weight were chosen by closed-loop batches (issue 13; docs/
  // contract.md): without the orbit-tangent term a plan that starts a loop at the turn-rate
  // bound cannot see its end, and with Table 1's pr = 2e5 against pd = 5e6 the plan trades
  // tens of metres of standoff for a degree of phase. pt = pr: at pr / 4 a few routes in 80
  // still looped 100-250 m off the circle.
  TerminalCost terminal_cost = TerminalCost::OrbitTangent;
  double pr = 1e6, pd = 5e6, qr = -1, qd = -1, pt = 1e6;
  double rv = 1e2, rw = 5e1;
  double mu_v = 1e3, mu_w = 1e3, mu_c = 1e3;
  int max_iterations = 30;
  double tolerance = 1e-9;
  double initial_step = 0.3;  // paper solver: Delta_0 (Table 1)
  double step_shrink = 0.8;   // paper solver: epsilon (Table 1)

  // The stage weights NmpcOptions takes: the given ones, or pr/N, pd/N for -1.
  double stageStandoffWeight() const { return qr < 0 ? pr / horizon : qr; }
  double stagePhaseWeight() const { return qd < 0 ? pd / horizon : qd; }

  static const std::vector<options::Key<NmpcSection>>& keys() {
    using S = NmpcSection;
    using options::atLeast;
    static const std::vector<options::Key<S>> k = {
        {"horizon", &S::horizon, options::closed(1, kMaxHorizon), "N"},
        {"solver", &S::solver,
         "paper: eq. 53's gradient steps; scaled_gradient: the same in u/umax units; lm: "
         "Levenberg-Marquardt; riccati: the same LM steps, each by a Riccati recursion (O(N))"},
        {"prediction", &S::prediction,
         "euler: eq. 4 as printed; exact_lag: the speed and turn-rate lags integrated exactly"},
        {"phase_term", &S::phase_term,
         "paper: eq. 29's inner product (scaled by the ranges); angular: 1 - cos of the gap "
         "error"},
        {"orbit_restart", &S::orbit_restart, "also solve from the nominal orbit, keep the better"},
        {"terminal_cost", &S::terminal_cost,
         "cost-to-go beyond the horizon: none (the paper's terminal terms only); orbit_tangent: "
         "pt (1 - cos) of the last predicted heading against the orbit's tangent"},
        {"pr", &S::pr, atLeast(0), "terminal standoff weight"},
        {"pd", &S::pd, atLeast(0), "terminal phase weight"},
        {"qr", &S::qr, atLeast(-1), "-1 = pr/N"},
        {"qd", &S::qd, atLeast(-1), "-1 = pd/N"},
        {"pt", &S::pt, atLeast(0), "terminal orbit-tangent weight (terminal_cost orbit_tangent)"},
        {"rv", &S::rv, atLeast(0), "speed-command weight"},
        {"rw", &S::rw, atLeast(0), "turn-rate-command weight"},
        {"mu_v", &S::mu_v, atLeast(0), "speed-limit penalty"},
        {"mu_w", &S::mu_w, atLeast(0), "turn-rate-limit penalty"},
        {"mu_c", &S::mu_c, atLeast(0), "collision penalty"},
        {"max_iterations", &S::max_iterations, options::closed(1, 100000),
         "solver iterations per solve"},
        {"tolerance", &S::tolerance, options::leftOpen(0, 1),
         "stop when a step lowers the cost by less than this fraction"},
        {"initial_step", &S::initial_step, options::above(0), "gradient solvers: Delta_0"},
        {"step_shrink", &S::step_shrink, options::leftOpen(0, 1), "gradient solvers: epsilon"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// The LVFG baseline (Table 1).
struct LvfgSection {
  static constexpr const char* kSection = "lvfg";
  double kv = 0.12;
  double kw = 2.0;
  bool exact_heading_rate = false;  // false: eq. 62 as printed
  // true: eq. 64 solved for the airspeed the phase loop commands (guidance/lvfg.h); the paper
  // solves it for vd (config/paper.yaml). Measured on five networks, still air and 8 m/s of
  // wind (docs/contract.md): LVFG's standoff error falls by 22-50 %.
  bool heading_for_speed = true;

  static const std::vector<options::Key<LvfgSection>>& keys() {
    using S = LvfgSection;
    static const std::vector<options::Key<S>> k = {
        {"kv", &S::kv, options::atLeast(0), "phase-keeping speed gain, 1/s"},
        {"kw", &S::kw, options::atLeast(0), "heading gain, 1/s"},
        {"exact_heading_rate", &S::exact_heading_rate,
         "false: eq. 62 as printed; true: the exact rate of the desired heading"},
        {"heading_for_speed", &S::heading_for_speed,
         "true: the field's heading is solved for the airspeed the phase loop commands; false: "
         "for vd (the paper)"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// The air the team flies in (guidance/wind.h, guidance/dryden.h) and what the aircraft make of
// it (guidance/wind_estimator.h).
struct WindSection {
  static constexpr const char* kSection = "wind";
  double speed_mps = 0;  // steady wind speed, m/s
  double from_deg = 0;   // the direction it blows from, clockwise from north (meteorological)
  Turbulence turbulence = Turbulence::None;
  // Each law predicts and compensates with its aircraft's own wind estimate; false: the laws
  // fly as in still air (the paper), to measure what the compensation is worth.
  bool compensation = true;
  double estimate_tau_s = 10;  // averaging time of each aircraft's wind estimate, s
  // The NMPC's phase weight gives way when the wind eats the airspeed margin (NmpcProblem::
  // phase_weight_scale): the antipodal spacing then cannot be held without leaving the circle.
  bool phase_relief = true;

  static const std::vector<options::Key<WindSection>>& keys() {
    using S = WindSection;
    static const std::vector<options::Key<S>> k = {
        {"speed_mps", &S::speed_mps, options::closed(0, 30), "steady wind speed, m/s"},
        {"from_deg", &S::from_deg, options::closed(0, 360),
         "direction the wind blows from, deg clockwise from north (270: a west wind)"},
        {"turbulence", &S::turbulence,
         "Dryden gusts (MIL-F-8785C low altitude, at uav.altitude_m): none, light, moderate, "
         "severe"},
        {"compensation", &S::compensation,
         "the laws predict and compensate with each aircraft's wind estimate (false: as in "
         "still air)"},
        {"estimate_tau_s", &S::estimate_tau_s, options::leftOpen(0, 3600),
         "averaging time of each aircraft's wind estimate (ground minus air velocity), s"},
        {"phase_relief", &S::phase_relief,
         "the NMPC's phase weight gives way as the wind estimate eats the airspeed margin "
         "(false: fixed weights)"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

}  // namespace standoff::guidance
