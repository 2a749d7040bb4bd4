#include "cosim/chase.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cosim/atomic_file.h"
#include "cosim/fault_metrics.h"
#include "cosim/metrics.h"
#include "cosim/placement.h"
#include "cosim/seeds.h"
#include "cosim/sumocfg.h"
#include "cosim/team.h"
#include "cosim/traffic_source.h"
#include "render/chase_video.h"
#include "render/figures.h"
#include "render/timeseries.h"
#include "sumo_net/osm_import.h"
#include "sumo_net/random_trips.h"
#include "sumo_net/road_network.h"
#include "sumo_net/xml_text.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The inputs of a run, resolved: which network, which traffic, which target.
struct ResolvedInputs {
  std::string net_path;  // may be empty (trajectory replay without --net)
  std::vector<std::string> user_routes;
  std::optional<sumo_net::RoadNetwork> network;
  std::string traci_host;
  int traci_port = 0;
};

void checkFileExists(const std::string& path, const std::string& option) {
  if (!fs::is_regular_file(path)) throw InputError(option + " " + path + ": no such file");
  std::ifstream probe(path);
  if (!probe) throw InputError(option + " " + path + ": cannot read the file");
}

void parseTraci(const std::string& spec, ResolvedInputs& in) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw InputError("--traci '" + spec + "': expected HOST:PORT");
  in.traci_host = spec.substr(0, colon);
  const std::string port = spec.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (*end != '\0' || p <= 0 || p > 65535)
    throw InputError("--traci '" + spec + "': port must be a number in 1..65535");
  in.traci_port = static_cast<int>(p);
}

ResolvedInputs resolveInputs(const ChaseRequest& r) {
  int traffic_inputs = !r.sumocfg.empty() + !r.osm.empty() + !r.trajectory.empty();
  if (!r.net.empty() && (!r.sumocfg.empty() || !r.osm.empty()))
    throw InputError(
        "--net cannot be combined with --sumocfg or --osm (the network would be ambiguous)");
  if (traffic_inputs > 1) throw InputError("choose one of --sumocfg, --osm and --trajectory");
  if (!r.traci.empty() && !r.trajectory.empty())
    throw InputError("--traci cannot be combined with --trajectory");
  if (!r.target.empty() && !r.trajectory.empty())
    throw InputError(
        "--target cannot be combined with --trajectory (the trajectory is the target)");
  if (!(r.duration_s > 0) || !std::isfinite(r.duration_s))
    throw InputError("--duration must be a positive number of seconds");
  if (r.laws.empty()) throw InputError("--guidance: no guidance law selected");

  ResolvedInputs in;
  if (!r.traci.empty()) parseTraci(r.traci, in);
  if (!r.trajectory.empty()) {
    checkFileExists(r.trajectory, "--trajectory");
    in.net_path = r.net;
  } else if (!r.sumocfg.empty()) {
    checkFileExists(r.sumocfg, "--sumocfg");
    try {
      SumoConfigFiles files = readSumoConfig(r.sumocfg);
      in.net_path = files.net;
      in.user_routes = files.routes;
    } catch (const std::exception& e) {
      throw InputError(std::string("--sumocfg ") + e.what());
    }
  } else if (!r.osm.empty()) {
    checkFileExists(r.osm, "--osm");
    try {
      in.net_path = sumo_net::convertOsm(r.osm, (fs::path(r.out_dir) / "sumo").string());
    } catch (const std::exception& e) {
      throw InputError(std::string("--osm ") + e.what());
    }
  } else {
    in.net_path = r.net.empty() ? defaultNetworkPath() : r.net;
    if (!r.net.empty()) checkFileExists(r.net, "--net");
  }
  if (!in.net_path.empty()) {
    try {
      in.network = sumo_net::loadRoadNetwork(in.net_path);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    if (r.target.empty() && r.trajectory.empty() && in.network->passengerEdges().empty())
      throw InputError(in.net_path + ": the network has no roads open to passenger cars");
  }
  return in;
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// DIR/sumo/run.sumocfg: plain `sumo -c` replays the same traffic (background and target).
void writeReplayConfig(const fs::path& sumo_dir, const std::string& net,
                       const std::vector<std::string>& routes, const Scenario& s, uint64_t seed,
                       double end_time) {
  std::string joined;
  for (const auto& f : routes) joined += (joined.empty() ? "" : ",") + sumo_net::xmlEscaped(f);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- written by standoff: `sumo -c run.sumocfg` replays this run's traffic -->\n"
    << "<configuration>\n  <input>\n    <net-file value=\"" << sumo_net::xmlEscaped(absolute(net))
    << "\"/>\n";
  if (!joined.empty()) x << "    <route-files value=\"" << joined << "\"/>\n";
  x << "  </input>\n  <time>\n    <begin value=\"0\"/>\n    <end value=\"" << end_time
    << "\"/>\n    <step-length value=\"" << s.sumo_step_s << "\"/>\n  </time>\n"
    << "  <processing>\n    <time-to-teleport value=\"" << static_cast<int>(s.time_to_teleport_s)
    << "\"/>\n    <ignore-route-errors value=\"true\"/>\n  </processing>\n"
    << "  <random_number>\n    <seed value=\"" << (seed % 2147483647)
    << "\"/>\n  </random_number>\n"
    << "  <report>\n    <no-step-log value=\"true\"/>\n    <no-warnings value=\"true\"/>\n  "
       "</report>\n"
    << "</configuration>\n";
  writeFileAtomically((sumo_dir / "run.sumocfg").string(), x.str());
}

void writeTargetRoute(const fs::path& path, const TrafficSource& source) {
  std::string edges;
  for (const auto& e : source.drivenEdges())
    edges += (edges.empty() ? "" : " ") + sumo_net::xmlEscaped(e);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n"
    << "  <!-- the edges the target drove, in order -->\n"
    << "  <vehicle id=\"" << sumo_net::xmlEscaped(source.targetId()) << "\" depart=\""
    << source.targetDepartTime()
    << "\" departLane=\"best\" departPos=\"base\" departSpeed=\"max\">\n"
    << "    <route edges=\"" << edges << "\"/>\n  </vehicle>\n</routes>\n";
  writeFileAtomically(path.string(), x.str());
}

// Progress on stderr: a bar on a terminal, a line every 10 % otherwise.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(enabled && ::isatty(STDERR_FILENO)) {}
  void update(double t, double total) {
    if (!enabled_) return;
    const int pct = static_cast<int>(100.0 * std::min(1.0, t / total));
    if (tty_) {
      if (pct == last_) return;
      const int filled = pct * 30 / 100;
      std::fprintf(stderr, "\rstandoff run [%s%s] %3d%%  t = %.0f / %.0f s",
                   std::string(filled, '#').c_str(), std::string(30 - filled, '.').c_str(), pct, t,
                   total);
      std::fflush(stderr);
    } else if (pct / 10 != last_ / 10) {
      std::fprintf(stderr, "standoff run: %d%% (t = %.0f of %.0f s)\n", pct, t, total);
    }
    last_ = pct;
  }
  void done() {
    if (tty_ && last_ >= 0) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_, tty_;
  int last_ = -1;
};

// Counts stop episodes with hysteresis, so that creeping in a queue is one stop, not many.
class StopCounter {
 public:
  void add(double speed) {
    if (moving_ && speed < 0.5) {
      moving_ = false;
      ++stops_;
    } else if (!moving_ && speed > 2.0) {
      moving_ = true;
    }
  }
  int stops() const { return stops_; }

 private:
  bool moving_ = true;
  int stops_ = 0;
};

nlohmann::json lawJson(const LawMetrics& m) {
  nlohmann::json per_uav = nlohmann::json::array();
  for (size_t i = 0; i < m.per_uav.size(); ++i)
    per_uav.push_back({{"uav", i},
                       {"mean_standoff_error_m", m.per_uav[i].mean_standoff_error_m},
                       {"uv_consumption", m.per_uav[i].uv_consumption},
                       {"uw_consumption", m.per_uav[i].uw_consumption},
                       {"target_rmse_single_m", m.target_rmse_single_m[i]},
                       {"steps", m.per_uav[i].steps}});
  return {{"per_uav", per_uav},
          {"mean_standoff_error_m", m.mean_standoff_error_m},
          {"rms_standoff_error_m", m.rms_standoff_error_m},
          {"mean_phase_error_deg", m.mean_phase_error_deg},
          {"uv_consumption", m.uv_consumption},
          {"uw_consumption", m.uw_consumption},
          {"min_separation_m", m.min_separation_m},
          {"target_rmse_m", m.target_rmse_m},
          {"target_rmse_single_m", m.target_rmse_single_m},
          {"limit_violation_frac", m.limit_violation_frac},
          {"solve_us_mean", m.solve_us_mean},
          {"solve_us_p99", m.solve_us_p99},
          {"steps", m.steps}};
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json windowJson(const ErrorWindow& w) {
  return {{"mean_standoff_error_m", w.mean_standoff_error_m},
          {"mean_phase_error_deg", optionalJson(w.mean_phase_error_deg)},
          {"steps", w.steps}};
}

nlohmann::json faultJson(const FaultReport& f, const FaultOptions& o) {
  return {{"uav", f.uav},
          {"at_s", f.at_s},
          {"survivors", f.survivors},
          {"before", windowJson(f.before)},
          {"after", windowJson(f.after)},
          {"detected_s", optionalJson(f.detected_s)},
          {"respace_tolerance_deg", o.respace_tolerance_deg},
          {"respace_hold_s", o.respace_hold_s},
          {"respace_time_s", optionalJson(f.respace_time_s)}};
}

// The ages of the newest message the agent holds from each slot, "-" for itself: "-;1;9".
std::string partnerAges(const UavAgent& agent, int team_size) {
  std::string out;
  for (int j = 0; j < team_size; ++j) {
    if (j) out += ';';
    out += j == agent.id() ? "-" : std::to_string(agent.teamView().ageSteps(j));
  }
  return out;
}

render::TimeseriesRow makeRow(Law law, double t, const UavAgent& agent, const AgentDecision& d,
                              const TargetTruth& truth, const Scenario& s, double gap_rad,
                              bool lost) {
  render::TimeseriesRow row;
  const auto& x = agent.state();
  row.guidance = lawName(law);
  row.t = t;
  row.uav = agent.id();
  row.x = x(0);
  row.y = x(1);
  row.psi = x(2);
  row.v = x(3);
  row.omega = x(4);
  row.u_v = d.flown(0);
  row.u_omega = d.flown(1);
  row.target_x = truth.position.x();
  row.target_y = truth.position.y();
  row.target_vx = truth.velocity.x();
  row.target_vy = truth.velocity.y();
  if (d.has_estimate) {
    row.est_x = d.fused.x(0);
    row.est_y = d.fused.x(3);
    row.est_vx = d.fused.x(1);
    row.est_vy = d.fused.x(4);
    row.est_pxx = d.fused.P(0, 0);
    row.est_pxy = d.fused.P(0, 3);
    row.est_pyy = d.fused.P(3, 3);
  }
  if (!lost && agent.lastRange()) row.range_m = *agent.lastRange();
  row.standoff_error_m = std::fabs((x.head<2>() - truth.position).norm() - s.rd);
  row.phase_deg = gap_rad * 180.0 / M_PI;
  row.solve_us = lost ? 0 : d.solve_us;
  row.iterations = lost ? 0 : d.iterations;
  row.target_heading = truth.heading_rad;
  row.lost = lost;
  // A lost UAV's row holds where it was lost; what it measured, solved or believed is no longer
  // news, so those columns stay at their "none" values.
  row.measured = !lost && agent.measuredThisStep();
  if (!lost) {
    row.team_n = agent.teamView().size();
    row.partner_age_steps = partnerAges(agent, s.uavs);
  }
  return row;
}

std::unique_ptr<TrafficSource> makeSource(const ChaseRequest& r, const ResolvedInputs& in,
                                          const fs::path& sumo_dir,
                                          std::vector<std::string>& generated_routes) {
  if (!r.trajectory.empty()) return makeTrajectorySource(r.trajectory);
  const Scenario& s = r.scenario;
  TrafficRequest t;
  t.net_path = in.net_path;
  t.sumocfg_path = r.sumocfg;
  t.target_id = r.target;
  t.seed = r.seed;
  t.step_s = s.sumo_step_s;
  t.traffic_warmup_s = s.traffic_warmup_s;
  t.target_min_route_m = s.target_min_route_m;
  t.target_continuous = s.target_continuous;
  t.time_to_teleport_s = s.time_to_teleport_s;
  t.log_path = (sumo_dir / "sumo.log").string();
  // Background traffic per seed, unless the user's configuration or server brings its own.
  if (r.sumocfg.empty() && r.traci.empty() && s.traffic_period_s > 0 && in.network) {
    sumo_net::TripOptions trips;
    trips.begin_s = 0;
    trips.end_s = s.traffic_warmup_s + r.duration_s + 60;
    trips.period_s = s.traffic_period_s;
    const std::string path = (sumo_dir / "background.rou.xml").string();
    sumo_net::writeRandomTrips(*in.network, trips, deriveSeed(r.seed, SeedStream::Route, 7), path);
    t.route_files.push_back(path);
    generated_routes.push_back(path);
  }
  if (!r.traci.empty()) return makeTraciSource(t, in.traci_host, in.traci_port);
  return makeLibsumoSource(t);
}

}  // namespace

std::string defaultNetworkPath() {
  if (const char* env = std::getenv("STANDOFF_DEFAULT_NET")) return env;
  return STANDOFF_DEFAULT_NET;
}

void checkChaseRequest(const ChaseRequest& r) {
  try {
    validateScenario(r.scenario);
  } catch (const ScenarioError& e) {
    throw InputError(e.what());
  }
  resolveInputs(r);
}

nlohmann::json runChase(const ChaseRequest& r) {
  const auto t_start = Clock::now();
  const Scenario& s = r.scenario;
  try {
    validateScenario(s);
  } catch (const ScenarioError& e) {
    throw InputError(e.what());
  }
  ResolvedInputs in = resolveInputs(r);

  const fs::path out(r.out_dir);
  const fs::path sumo_dir = out / "sumo";
  std::error_code ec;
  fs::create_directories(sumo_dir, ec);
  if (ec)
    throw InputError("--out " + r.out_dir + ": cannot create the directory (" + ec.message() + ")");
  // A summary from an earlier run in this directory must not outlive a failure of this one.
  fs::remove(out / "summary.json", ec);
  writeFileAtomically((out / "scenario.yaml").string(), scenarioToYaml(s));

  std::vector<std::string> generated_routes;
  std::unique_ptr<TrafficSource> source;
  double traffic_s = 0;
  auto t0 = Clock::now();
  try {
    source = makeSource(r, in, sumo_dir, generated_routes);
    source->start();
  } catch (const TrafficInputError& e) {
    throw InputError(e.what());
  }
  traffic_s += secondsSince(t0);

  // Both laws start from the same placement around the target's first position.
  const TargetTruth first = source->current();
  const auto placement =
      initialPlacement(first.position, s, deriveSeed(r.seed, SeedStream::Placement));
  std::vector<Team> teams;
  std::vector<MetricsAccumulator> metrics;
  std::vector<FaultAccumulator> faults;
  const MetricsOptions mo{s.warmup_s, s.Ts, s.rd, s.v0, s.vmax, s.wmax};
  FaultOptions fo;
  fo.uav = s.fault_uav;
  fo.warmup_s = s.warmup_s;
  fo.rd = s.rd;
  for (Law law : r.laws) {
    teams.emplace_back(s, law, placement, r.seed);
    metrics.emplace_back(s.uavs, mo);
    faults.emplace_back(fo);
  }

  std::unique_ptr<render::ChaseVideo> video;
  double render_s = 0;
  if (!r.video.path.empty()) {
    if (!in.network)
      throw InputError("--video needs a road network (give --net with --trajectory)");
    render::RenderOptions ro;
    ro.output_path = r.video.path;
    ro.width = r.video.width;
    ro.height = r.video.height;
    ro.fps = r.video.fps;
    ro.speed = r.video.speed;
    ro.frames_dir = r.video.frames_dir;
    if (r.video.whole_network) ro.camera = render::CameraMode::kWholeNetwork;
    if (const std::string bad = ro.validate(); !bad.empty()) throw InputError("--video: " + bad);
    std::vector<std::string> names;
    for (Law law : r.laws) names.push_back(lawName(law));
    try {
      video = std::make_unique<render::ChaseVideo>(*in.network, ro, names, s.rd);
    } catch (const std::exception& e) {
      throw InputError(std::string("--video: ") + e.what());
    }
  }

  const std::string ts_path = (out / "timeseries.csv").string();
  std::ofstream ts(temporaryPathFor(ts_path), std::ios::trunc);
  if (!ts) throw InputError("--out " + r.out_dir + ": cannot write timeseries.csv");
  render::writeTimeseriesHeader(ts);

  Progress progress(r.progress);
  StopCounter stops;
  double speed_sum = 0;
  int speed_n = 0;
  double guidance_s = 0;
  std::vector<render::TimeseriesRow> rows;
  int step = 0;
  TargetTruth truth = first;
  std::string end_reason = "duration";
  try {
    while (true) {
      rows.clear();
      stops.add(truth.speed_mps);
      speed_sum += truth.speed_mps;
      ++speed_n;
      for (size_t l = 0; l < teams.size(); ++l) {
        Team& team = teams[l];
        const auto& decisions = team.decide(step, truth.position);
        std::vector<UavSample> samples(team.size());
        for (int i = 0; i < team.size(); ++i) {
          const UavAgent& a = team.agent(i);
          const AgentDecision& d = decisions[i];
          UavSample& u = samples[i];
          u.position = a.state().head<2>();
          u.command = d.command;
          u.flown = d.flown;
          u.has_estimate = d.has_estimate;
          u.fused_estimate = tracking::positionOf(d.fused.x);
          u.own_estimate = tracking::positionOf(a.ekf().state());
          u.has_estimate = d.has_estimate && a.ekf().initialised();
          u.solve_us = d.solve_us;
          u.lost = team.lost(i);
          u.team_size = u.lost ? 0 : a.teamView().size();
          if (!u.lost) guidance_s += d.solve_us * 1e-6;
        }
        metrics[l].add(truth.t, truth.position, samples);
        faults[l].add(truth.t, truth.position, samples);
        for (int i = 0; i < team.size(); ++i) {
          // phase_deg: the gap to the next slot still flying (0 for a lone survivor).
          int next = (i + 1) % team.size();
          while (next != i && samples[next].lost) next = (next + 1) % team.size();
          const double gap = slotGap(truth.position, samples[i].position, samples[next].position);
          rows.push_back(makeRow(team.law(), truth.t, team.agent(i), decisions[i], truth, s, gap,
                                 samples[i].lost));
        }
      }
      for (const auto& row : rows) render::writeTimeseriesRow(ts, row);
      if (video) {
        const auto tv = Clock::now();
        video->addStep(render::roundTripThroughText(rows));
        render_s += secondsSince(tv);
      }
      progress.update(truth.t, r.duration_s);
      if (truth.t + s.Ts > r.duration_s + 1e-9) break;
      for (Team& team : teams) team.fly();
      t0 = Clock::now();
      truth = source->advance(s.Ts);
      traffic_s += secondsSince(t0);
      if (source->driveEnd() != DriveEnd::Running) {
        end_reason = source->driveEnd() == DriveEnd::Arrived ? "arrived" : "teleported";
        break;
      }
      ++step;
    }
  } catch (const SimulationError&) {
    progress.done();
    throw;
  }
  progress.done();
  const double sumo_end = source->targetDepartTime() + truth.t + s.Ts;
  source->close();

  ts.close();
  if (!ts) throw SimulationError("timeseries.csv: write failed");
  commitTemporary(ts_path);
  if (video) {
    const auto tv = Clock::now();
    try {
      video->finish();
    } catch (const std::exception& e) {
      throw SimulationError(std::string("video: ") + e.what());
    }
    render_s += secondsSince(tv);
  }

  if (source->sourceName() != "trajectory" && !in.net_path.empty()) {
    std::vector<std::string> routes = in.user_routes;
    for (const auto& g : generated_routes) routes.push_back(g);
    if (r.target.empty()) {
      writeTargetRoute(sumo_dir / "target.rou.xml", *source);
      routes.push_back((sumo_dir / "target.rou.xml").string());
    }
    writeReplayConfig(sumo_dir, in.net_path, routes, s, r.seed, sumo_end);
  }

  double estimation_s = 0;
  for (const Team& team : teams) estimation_s += team.estimationSeconds();

  nlohmann::json summary;
  summary["schema"] = "standoff.summary.v1";
  summary["seed"] = r.seed;
  summary["version"] = STANDOFF_VERSION;
  summary["scenario"] = s.name;
  summary["uavs"] = s.uavs;
  nlohmann::json net = {{"path", in.net_path}, {"edges", 0}, {"boundary_m", {0, 0, 0, 0}}};
  if (in.network) {
    net["edges"] = in.network->nonInternalEdgeCount();
    const auto& b = in.network->boundary_m;
    net["boundary_m"] = {b[0], b[1], b[2], b[3]};
  }
  summary["network"] = net;
  summary["target"] = {{"id", source->targetId()},
                       {"source", source->sourceName()},
                       {"route_length_m", source->routeLengthM()},
                       {"duration_s", truth.t},
                       {"mean_speed_mps", speed_n ? speed_sum / speed_n : 0.0},
                       {"stops", stops.stops()},
                       {"end", end_reason}};
  summary["warmup_s"] = s.warmup_s;
  nlohmann::json laws = nlohmann::json::object();
  for (size_t l = 0; l < teams.size(); ++l) {
    nlohmann::json law = lawJson(metrics[l].result());
    if (const auto fault = faults[l].result()) law["fault"] = faultJson(*fault, fo);
    laws[lawName(teams[l].law())] = law;
  }
  summary["guidance"] = laws;

  if (r.figures) {
    const auto tf = Clock::now();
    try {
      render::writeFigures(r.out_dir, (out / "figures").string());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "standoff: figures not written: %s\n", e.what());
    }
    render_s += secondsSince(tf);
  }
  summary["timing_s"] = {{"traffic", traffic_s},
                         {"estimation", estimation_s},
                         {"guidance", guidance_s},
                         {"render", render_s},
                         {"total", secondsSince(t_start)}};
  writeFileAtomically((out / "summary.json").string(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace standoff::cosim
