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
#include "cosim/drive_stats.h"
#include "cosim/fault_metrics.h"
#include "cosim/metrics.h"
#include "cosim/placement.h"
#include "cosim/replay_files.h"
#include "cosim/run_inputs.h"
#include "cosim/run_progress.h"
#include "cosim/seeds.h"
#include "cosim/summary_json.h"
#include "cosim/team.h"
#include "cosim/traffic_source.h"
#include "render/chase_video.h"
#include "render/figures.h"
#include "render/timeseries.h"
#include "sumo_net/road_network.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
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
    source = makeTrafficSource(r, in, sumo_dir, generated_routes);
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
    Scenario replayed = s;  // a TraCI server ran at its own step, not control.sumo_step_s
    if (in.server_step_s > 0) replayed.sumo_step_s = in.server_step_s;
    writeReplayConfig(sumo_dir, in.net_path, routes, replayed, r.seed, sumo_end);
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
