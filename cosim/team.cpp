#include "cosim/team.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cosim/seeds.h"

namespace standoff::cosim {

AgentConfig agentConfig(const Scenario& s, Law law, int id) {
  AgentConfig c;
  c.law = law;
  c.id = id;
  c.team_size = s.uavs;
  c.timeout_steps = s.link_timeout_steps;
  c.Ts = s.Ts;
  c.fusion = s.fusion;
  c.truth_substeps = s.truth_substeps;

  c.ekf.Ts = s.Ts;
  c.ekf.alpha = s.alpha;
  c.ekf.sigma_a = s.sigma_a;
  c.ekf.init_velocity_sigma_mps = s.ekf_init_velocity_sigma_mps;
  c.ekf.init_acceleration_sigma_mps2 = s.ekf_init_acceleration_sigma_mps2;
  c.ekf.gate_probability = s.ekf_gate_probability;

  // Radar noise per UAV; a team larger than the list reuses it cyclically.
  c.radar.sigma_r_m = s.radar_sigma_r_m[id % s.radar_sigma_r_m.size()];
  c.radar.sigma_phi_deg = s.radar_sigma_phi_deg[id % s.radar_sigma_phi_deg.size()];
  if (s.radar_max_range_m > 0) c.radar.max_range_m = s.radar_max_range_m;
  c.radar.detection_probability = s.radar_detection_probability;

  c.limits = guidance::AircraftLimits{s.v0, s.vmax, s.wmax, s.hard_limits};
  c.dynamics = guidance::UavDynamics{s.tau_v, s.tau_w};

  guidance::NmpcOptions& n = c.nmpc;
  n.ts = s.Ts;
  n.horizon = s.nmpc_horizon;
  n.v0 = s.v0;
  n.rd = s.rd;
  n.rc = s.rc;
  n.vmax = s.vmax;
  n.wmax = s.wmax;
  n.tau_v = s.tau_v;
  n.tau_w = s.tau_w;
  n.pr = s.nmpc_pr;
  n.pd = s.nmpc_pd;
  n.qr = s.nmpcQr();
  n.qd = s.nmpcQd();
  n.rv = s.nmpc_rv;
  n.rw = s.nmpc_rw;
  n.mu_v = s.nmpc_mu_v;
  n.mu_w = s.nmpc_mu_w;
  n.mu_c = s.nmpc_mu_c;
  n.prediction =
      s.nmpc_prediction == "euler" ? guidance::Prediction::Euler : guidance::Prediction::ExactLag;
  n.phase_term =
      s.nmpc_phase_term == "paper" ? guidance::PhaseTerm::Paper : guidance::PhaseTerm::Angular;
  n.orbit_restart = s.nmpc_orbit_restart;
  n.solver = s.nmpc_solver == "paper" ? guidance::NmpcSolver::Paper
                                      : guidance::NmpcSolver::LevenbergMarquardt;
  // The solver keeps the plan inside the box exactly when the aircraft cannot fly outside it.
  n.hard_limits = s.hard_limits;
  n.max_iterations = s.nmpc_max_iterations;
  n.tolerance = s.nmpc_tolerance;
  n.initial_step = s.nmpc_initial_step;
  n.step_shrink = s.nmpc_step_shrink;

  c.lvfg.vd = s.v0;
  c.lvfg.rd = s.rd;
  c.lvfg.kv = s.lvfg_kv;
  c.lvfg.kw = s.lvfg_kw;
  c.lvfg.exact_heading_rate = s.lvfg_exact_heading_rate;
  return c;
}

// The first control step at or after fault_at_s (step k is at t = k Ts). A fault later than any
// run could reach is clamped to a step no run reaches (a plain int cast of 1e300 / Ts would be
// undefined behaviour, in practice INT_MIN: the UAV lost at t = 0).
int64_t faultStep(double fault_at_s, double Ts) {
  const double k = std::ceil(fault_at_s / Ts - 1e-9);
  constexpr double kNever = 9.0e18;  // < INT64_MAX, far beyond any step counter
  if (!(k < kNever)) return static_cast<int64_t>(kNever);
  return static_cast<int64_t>(std::max(0.0, k));
}

Team::Team(const Scenario& s, Law law, const std::vector<guidance::UavState>& initial,
           uint64_t seed)
    : law_(law),
      link_(s.uavs, LinkOptions{s.link_delay_steps, s.link_loss_probability, s.link_burst_length},
            deriveSeed(seed, SeedStream::Link), s.nmpc_horizon),
      lost_(s.uavs, false),
      fault_uav_(s.fault_uav),
      fault_step_(faultStep(s.fault_at_s, s.Ts)) {
  for (int i = 0; i < s.uavs; ++i)
    // Radar streams depend on the seed and the slot only, so both laws see the same noise.
    agents_.emplace_back(agentConfig(s, law, i), initial[i],
                         deriveSeed(seed, SeedStream::Radar, i));
  decisions_.resize(s.uavs);
  outbox_.plan.setZero(2, s.nmpc_horizon);
}

const std::vector<AgentDecision>& Team::decide(int step, const Eigen::Vector2d& target_true) {
  const auto start = std::chrono::steady_clock::now();
  if (fault_uav_ >= 0 && step >= fault_step_ && !lost_[fault_uav_]) {
    lost_[fault_uav_] = true;
    link_.silence(fault_uav_);
  }
  for (UavAgent& a : agents_)
    if (!lost_[a.id()]) a.sense(target_true);
  for (const UavAgent& a : agents_) {
    if (lost_[a.id()]) continue;
    a.writeMessage(step, outbox_);
    link_.send(outbox_, step);
  }
  double guidance_s = 0;
  for (UavAgent& a : agents_) {
    if (lost_[a.id()]) continue;  // its last decision stays, for the record
    a.receive(link_.deliver(a.id(), step));
    decisions_[a.id()] = a.decide(step);
    guidance_s += decisions_[a.id()].solve_us * 1e-6;
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  estimation_s_ += total - guidance_s;
  return decisions_;
}

void Team::fly() {
  for (UavAgent& a : agents_)
    if (!lost_[a.id()]) a.fly(decisions_[a.id()].flown);
}

}  // namespace standoff::cosim
