#include "cosim/team.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cosim/seeds.h"
#include "guidance/dryden.h"
#include "guidance/section_options.h"

namespace standoff::cosim {

// The one place where the scenario's sections become the modules' runtime options: control.Ts
// is every module's period, and uav/standoff reach the NMPC, the LVFG and the aircraft alike.
AgentConfig agentConfig(const Scenario& s, Law law, int id,
                        std::shared_ptr<const tracking::RoadMap> road_map,
                        std::shared_ptr<const tracking::RoadSignals> signals) {
  AgentConfig c;
  c.law = law;
  // Road without a map: singer (runChase tells the user, trackerFallbackNote).
  c.tracker = flownTrackerModel(s.tracker.model, road_map != nullptr);
  if (c.tracker == TrackerModel::Road) {
    c.road_map = std::move(road_map);
    c.road_signals = std::move(signals);
  }
  c.road_tracker.predict_along_road = s.tracker.prediction == TrackerPrediction::Road;
  c.road_tracker.fold_back_margin_m = s.tracker.fold_back_m;
  c.road_tracker.exit_free_flow = s.tracker.exit_free_flow;
  c.road_tracker.prediction_lanes = s.tracker.prediction_lanes;
  c.road_tracker.learn_speed_factor = s.tracker.learn_speed_factor;
  c.road_tracker.junction_approach = s.tracker.junction_approach;
  c.id = id;
  c.team_size = s.uav.count;
  c.timeout_steps = s.link.timeout_steps;
  c.fusion = s.fusion.enabled;
  c.truth_substeps = s.uav.truth_substeps;
  c.wind_estimate_tau_s = s.wind.estimate_tau_s;
  c.wind_compensation = s.wind.compensation;
  c.altitude_m = s.uav.altitude_m;
  c.wind_phase_relief = s.wind.phase_relief;
  // Dryden's scale length depends on the altitude only, so the aircraft knows how fast a gust
  // decorrelates whatever the turbulence's severity (Taylor's frozen field at v0).
  c.gust_decay =
      std::exp(-s.control.Ts * s.uav.v0 / guidance::drydenScaleLengthM(s.uav.altitude_m));
  const double Ts = s.control.Ts;

  c.ekf.Ts = Ts;
  c.ekf.alpha = s.target_model.alpha;
  c.ekf.sigma_a = s.target_model.sigma_a;
  c.ekf.init_velocity_sigma_mps = s.ekf.init_velocity_sigma_mps;
  c.ekf.init_acceleration_sigma_mps2 = s.ekf.init_acceleration_sigma_mps2;
  c.ekf.gate_probability = s.ekf.gate_probability;

  // Radar noise per UAV; a team larger than the list reuses it cyclically.
  const tracking::RadarSection& radar = s.radar;
  c.radar.sigma_r_m = radar.sigma_r_m[id % radar.sigma_r_m.size()];
  c.radar.sigma_phi_deg = radar.sigma_phi_deg[id % radar.sigma_phi_deg.size()];
  if (radar.max_range_m > 0) c.radar.max_range_m = radar.max_range_m;
  c.radar.detection_probability = radar.detection_probability;

  const guidance::UavSection& uav = s.uav;
  c.limits = guidance::AircraftLimits{uav.v0, uav.vmax, uav.wmax, uav.hard_limits};
  c.dynamics = guidance::UavDynamics{uav.tau_v, uav.tau_w};

  c.nmpc = guidance::nmpcOptions(s.nmpc, uav, s.standoff, Ts);
  c.lvfg = guidance::lvfgOptions(s.lvfg, uav, s.standoff);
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

std::string externalLawNameProblem(const std::string& name) {
  if (name.empty()) return "a law's name must not be empty";
  if (name.size() > 32) return "'" + name + "' is longer than 32 characters";
  const auto letter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!letter(name[0]) ||
      !std::all_of(name.begin(), name.end(), [&](char c) { return letter(c) || digit(c); }))
    return "'" + name + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)";
  for (Law builtin : {Law::Nmpc, Law::Lvfg})
    if (name == lawName(builtin)) return "'" + name + "' is the name of a built-in law";
  return "";
}

Team::Team(const Scenario& s, Law law, const std::vector<guidance::UavState>& initial,
           uint64_t seed, std::shared_ptr<const tracking::RoadMap> road_map,
           std::shared_ptr<const tracking::RoadSignals> signals)
    : Team(s, law, lawName(law), nullptr, initial, seed, std::move(road_map), std::move(signals)) {}

Team::Team(const Scenario& s, const ExternalLaw& law,
           const std::vector<guidance::UavState>& initial, uint64_t seed,
           std::shared_ptr<const tracking::RoadMap> road_map,
           std::shared_ptr<const tracking::RoadSignals> signals)
    : Team(s, Law::External, law.name, law.make, initial, seed, std::move(road_map),
           std::move(signals)) {}

Team::Team(const Scenario& s, Law law, std::string name, const LawFactory& factory,
           const std::vector<guidance::UavState>& initial, uint64_t seed,
           std::shared_ptr<const tracking::RoadMap> road_map,
           std::shared_ptr<const tracking::RoadSignals> signals)
    : law_(law),
      name_(std::move(name)),
      link_(s.uav.count, s.link, deriveSeed(seed, SeedStream::Link), s.nmpc.horizon),
      wind_(s.wind, s.uav, s.control.Ts, seed),
      lost_(s.uav.count, false),
      fault_uav_(s.fault.uav),
      fault_step_(faultStep(s.fault.at_s, s.control.Ts)) {
  for (int i = 0; i < s.uav.count; ++i) {
    AgentConfig config = agentConfig(s, law, i, road_map, signals);
    config.law_factory = factory;
    // Radar streams depend on the seed and the slot only, so every law sees the same noise.
    agents_.emplace_back(config, initial[i], deriveSeed(seed, SeedStream::Radar, i));
  }
  decisions_.resize(s.uav.count);
  outbox_.plan.setZero(2, s.nmpc.horizon);
}

void Team::perceive(int step, const Eigen::Vector2d& target_true) {
  const auto start = std::chrono::steady_clock::now();
  if (fault_uav_ >= 0 && step >= fault_step_ && !lost_[fault_uav_]) {
    lost_[fault_uav_] = true;
    link_.silence(fault_uav_);
  }
  for (UavAgent& a : agents_)
    if (!lost_[a.id()]) a.sense(target_true, wind_.at(a.id()));
  for (const UavAgent& a : agents_) {
    if (lost_[a.id()]) continue;
    a.writeMessage(step, outbox_);
    link_.send(outbox_, step);
  }
  for (UavAgent& a : agents_) {
    if (lost_[a.id()]) continue;
    a.receive(link_.deliver(a.id(), step));
    a.perceive(step);
  }
  perceive_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const std::vector<AgentDecision>& Team::decide(int step) {
  const auto start = std::chrono::steady_clock::now();
  double guidance_s = 0;
  for (UavAgent& a : agents_) {
    if (lost_[a.id()]) continue;  // its last decision stays, for the record
    decisions_[a.id()] = a.decide(step);
    guidance_s += decisions_[a.id()].solve_us * 1e-6;
  }
  const double total =
      perceive_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  estimation_s_ += total - guidance_s;
  return decisions_;
}

void Team::fly() {
  for (UavAgent& a : agents_)
    if (!lost_[a.id()]) a.fly(decisions_[a.id()].flown);
  wind_.advance();
}

}  // namespace standoff::cosim
