#pragma once
// The scenario: every parameter of a chase (the paper's Table 1, the sensor noises of eqs. 67-68,
// radar options, initial placement, link, traffic), as one plain struct with defaults.
// Loaded from YAML, overridden with `--set key=value`, validated with errors that name the key,
// and written back as the effective scenario.yaml. Keys are dotted paths (`nmpc.horizon`).
#include <stdexcept>
#include <string>
#include <vector>

namespace standoff::cosim {

struct Scenario {
  std::string name = "default";

  // Timing.
  double Ts = 0.5;           // control and radar period, s (Table 1)
  double sumo_step_s = 0.1;  // SUMO step length, s
  double warmup_s = 60;      // metrics ignore control steps with t < warmup_s

  // Target model for the EKF (Singer).
  double alpha = 0.6;     // 1/s (Table 1)
  double sigma_a = 0.66;  // m/s^2 (Table 1)

  // Radars, one entry per UAV (cycled when the team is larger). Eqs. 67-68.
  std::vector<double> radar_sigma_r_m{5.0, 7.5};
  std::vector<double> radar_sigma_phi_deg{3.5, 2.0};
  double radar_max_range_m = 0;  // 0 = unlimited
  double radar_detection_probability = 1.0;

  // EKF.
  double ekf_init_velocity_sigma_mps = 10;
  double ekf_init_acceleration_sigma_mps2 = 2;
  double ekf_gate_probability = 0;  // 0 = no gate; else e.g. 0.9999

  // Fusion of own and partner tracks: true = fuse (the paper), false = own EKF only.
  bool fusion = true;

  // Team and aircraft (Table 1).
  int uavs = 2;
  double v0 = 40;     // nominal and LVFG desired speed, m/s
  double vmax = 10;   // |u_v - v0| <= vmax, m/s
  double wmax = 0.2;  // |u_omega| <= wmax, rad/s
  double tau_v = 1.0 / 3.0;
  double tau_w = 1.0 / 3.0;
  bool hard_limits = true;  // the aircraft saturates its commands (false: the paper's soft limits)
  int truth_substeps = 10;  // RK4 sub-steps per Ts for the flown aircraft

  // Standoff geometry (Table 1).
  double rd = 500;  // desired standoff distance, m
  double rc = 30;   // collision radius, m

  // NMPC (Table 1 weights; qr, qd < 0 mean the paper's pr/N, pd/N).
  int nmpc_horizon = 16;
  std::string nmpc_solver = "lm";             // paper | lm
  std::string nmpc_prediction = "exact_lag";  // euler | exact_lag
  std::string nmpc_phase_term = "angular";    // paper | angular
  bool nmpc_orbit_restart = true;
  double nmpc_pr = 2e5, nmpc_pd = 5e6, nmpc_qr = -1, nmpc_qd = -1;
  double nmpc_rv = 1e2, nmpc_rw = 5e1;
  double nmpc_mu_v = 1e3, nmpc_mu_w = 1e3, nmpc_mu_c = 1e3;
  int nmpc_max_iterations = 30;
  double nmpc_tolerance = 1e-9;
  double nmpc_initial_step = 0.3;  // paper solver: Delta_0 (Table 1)
  double nmpc_step_shrink = 0.8;   // paper solver: epsilon (Table 1)

  // LVFG baseline (Table 1).
  double lvfg_kv = 0.12;
  double lvfg_kw = 2.0;
  bool lvfg_exact_heading_rate = false;  // false: eq. 62 as printed

  // Link between agents (the paper's assumption: ideal).
  int link_delay_steps = 0;
  double link_loss_probability = 0;
  double link_burst_length = 0;  // mean loss burst, control steps; 0 = independent losses
  int link_timeout_steps = 6;    // a partner silent for longer is taken as lost

  // Fault: one UAV is lost (stops flying and transmitting) at a chase time.
  int fault_uav = -1;     // slot index; -1 = no fault
  double fault_at_s = 0;  // seconds since the target departed (the time base of the metrics)

  // Initial placement: each UAV at a random phase, outside the standoff circle.
  double placement_min_range_factor = 1.4;  // x rd
  double placement_max_range_factor = 2.2;  // x rd
  double placement_min_phase_gap_deg = 60;  // between any two UAVs

  // Traffic.
  double traffic_period_s = 2.0;     // one background trip every period (randomTrips -p)
  double traffic_warmup_s = 120;     // SUMO runs this long before the target departs
  double target_min_route_m = 2000;  // a random target's first route is at least this long
  bool target_continuous = true;     // a random target gets new destinations until the end
  double time_to_teleport_s = 300;   // SUMO --time-to-teleport

  double nmpcQr() const { return nmpc_qr < 0 ? nmpc_pr / nmpc_horizon : nmpc_qr; }
  double nmpcQd() const { return nmpc_qd < 0 ? nmpc_pd / nmpc_horizon : nmpc_qd; }
};

// Thrown for a bad scenario file, key or value; the message names the file and/or key.
struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reads a YAML scenario over the defaults (keys absent from the file keep their defaults).
Scenario loadScenario(const std::string& path);
// Applies one `key=value` override.
void applyOverride(Scenario& s, const std::string& assignment);
// Checks every range; throws ScenarioError naming the first bad key.
void validateScenario(const Scenario& s);
// The effective scenario as YAML, every key present.
std::string scenarioToYaml(const Scenario& s);
// All known keys, for --help and error messages.
std::vector<std::string> scenarioKeys();

}  // namespace standoff::cosim
