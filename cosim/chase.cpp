#include "cosim/chase.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/resources.h"
#include "cosim/drive_stats.h"
#include "cosim/fault_metrics.h"
#include "cosim/interrupt.h"
#include "cosim/metrics.h"
#include "cosim/placement.h"
#include "cosim/replay_files.h"
#include "cosim/run_folder.h"
#include "cosim/run_inputs.h"
#include "cosim/run_progress.h"
#include "cosim/scratch_dir.h"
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

// Video containers ffmpeg writes H.264 into; anything else named as --video is a mistake.
const std::vector<std::string> kVideoExtensions = {".mp4", ".mkv", ".mov", ".avi"};

// What runChase knows once every input is checked, before it touches the disk.
struct PreparedChase {
  ResolvedInputs inputs;
  std::optional<render::RenderOptions> video;
};

// The one validation layer: `standoff run --check`, the batch preflight and the run all go
// through it, so --check rejects exactly what the run would.
// An --osm file is converted into osm_cache_dir (empty: DIR/sumo, where a rerun finds it again).
PreparedChase prepareChase(const ChaseRequest& r, const std::string& osm_cache_dir) {
  try {
    validateScenario(r.scenario);
  } catch (const ScenarioError& e) {
    throw InputError(e.what());
  }
  if (r.out_dir.empty()) throw InputError("--out: no output directory given");
  checkOutputDirectory(r.out_dir, "--out");
  PreparedChase p;
  if (!r.video.path.empty()) {
    checkOutputFile(r.video.path, "--video", kVideoExtensions, r.out_dir);
    if (!r.video.frames_dir.empty()) checkOutputDirectory(r.video.frames_dir, "--frames");
    render::RenderOptions ro;
    ro.output_path = r.video.path;
    ro.width = r.video.width;
    ro.height = r.video.height;
    ro.fps = r.video.fps;
    ro.speed = r.video.speed;
    ro.frames_dir = r.video.frames_dir;
    if (r.video.whole_network) ro.camera = render::CameraMode::kWholeNetwork;
    std::string bad = ro.validate();
    // The frame count is known before the run: refuse millions of frames (or none) now.
    if (bad.empty()) bad = ro.validateFrameCount(r.duration_s);
    if (!bad.empty()) throw InputError("--video: " + bad);
    p.video = ro;
  }
  p.inputs = resolveInputs(r, osm_cache_dir);
  if (r.notice && !p.inputs.target_note.empty()) r.notice(p.inputs.target_note);
  // A TraCI server's network is known only after the handshake (runChase checks it then).
  if (p.video && !p.inputs.network && r.traci.empty())
    throw InputError("--video needs a road network (give --net with --trajectory)");
  return p;
}

// One guidance law's team and what is measured of it.
struct LawRun {
  Team team;
  MetricsAccumulator metrics;
  FaultAccumulator faults;
};

// A diverged integration or estimate must fail the run, not be averaged into its metrics.
void checkFinite(const LawRun& run, const TargetTruth& truth) {
  const char* what = nullptr;
  int uav = -1;
  if (!truth.position.allFinite() || !truth.velocity.allFinite()) what = "the target's truth";
  for (int i = 0; i < run.team.size() && !what; ++i) {
    if (run.team.lost(i)) continue;
    const UavAgent& a = run.team.agent(i);
    if (!a.state().allFinite()) what = "the aircraft state";
    if (a.ekf().initialised() && !a.ekf().state().allFinite()) what = "the target estimate";
    uav = i;
  }
  if (what)
    throw SimulationError(
        std::string(what) +
        (uav >= 0 ? " of " + std::string(lawName(run.team.law())) + " UAV " + std::to_string(uav)
                  : std::string()) +
        " became NaN or infinite at t = " + std::to_string(truth.t) +
        " s (the integration diverged: check uav.tau_v, uav.tau_w, "
        "uav.truth_substeps and the coordinates)");
}

// The samples the metrics see and the rows the record gets, for one law at one step.
void observeStep(LawRun& run, const TargetTruth& truth, const Scenario& s,
                 const std::vector<AgentDecision>& decisions, std::vector<UavSample>& samples,
                 std::vector<render::TimeseriesRow>& rows, double& guidance_s) {
  const Team& team = run.team;
  samples.assign(team.size(), UavSample{});
  for (int i = 0; i < team.size(); ++i) {
    const UavAgent& a = team.agent(i);
    const AgentDecision& d = decisions[i];
    UavSample& u = samples[i];
    u.position = a.state().head<2>();
    u.command = d.command;
    u.flown = d.flown;
    u.fused_estimate = tracking::positionOf(d.fused.x);
    u.own_estimate = tracking::positionOf(a.ekf().state());
    u.has_estimate = d.has_estimate && a.ekf().initialised();
    u.solve_us = d.solve_us;
    u.lost = team.lost(i);
    u.team_size = u.lost ? 0 : a.teamView().size();
    if (!u.lost) guidance_s += d.solve_us * 1e-6;
  }
  run.metrics.add(truth.t, truth.position, samples);
  run.faults.add(truth.t, truth.position, samples);
  for (int i = 0; i < team.size(); ++i) {
    // phase_deg: the gap to the next slot still flying (0 for a lone survivor).
    int next = (i + 1) % team.size();
    while (next != i && samples[next].lost) next = (next + 1) % team.size();
    const double gap = slotGap(truth.position, samples[i].position, samples[next].position);
    rows.push_back(
        makeRow(team.law(), truth.t, team.agent(i), decisions[i], truth, s, gap, samples[i].lost));
  }
}

// What the drive was like, for the summary's "target" object.
struct DriveStats {
  StopCounter stops;
  double speed_sum = 0;
  int speed_n = 0;
  std::string end_reason = "duration";
  void add(double speed) {
    stops.add(speed);
    speed_sum += speed;
    ++speed_n;
  }
};

// Wall time per part of the run, for summary.json's timing_s.
struct Timing {
  Clock::time_point start = Clock::now();
  double traffic = 0, guidance = 0, render = 0;
};

// The control loop: traffic -> radars -> agents -> link -> aircraft for every law on the same
// drive, each step recorded. Returns the truth of the last recorded step.
TargetTruth runLoop(const ChaseRequest& r, TrafficSource& source, std::vector<LawRun>& runs,
                    std::ostream& ts, render::ChaseVideo* video, DriveStats& drive,
                    Timing& timing) {
  const Scenario& s = r.scenario;
  Progress progress(r.progress);
  std::vector<render::TimeseriesRow> rows;
  std::vector<UavSample> samples;
  TargetTruth truth = source.current();
  struct ProgressDone {
    Progress& p;
    ~ProgressDone() { p.done(); }
  } progress_done{progress};
  for (int step = 0;; ++step) {
    if (runInterrupted()) throw Interrupted("interrupted");
    rows.clear();
    drive.add(truth.speed_mps);
    for (LawRun& run : runs) {
      const auto& decisions = run.team.decide(step, truth.position);
      checkFinite(run, truth);
      observeStep(run, truth, s, decisions, samples, rows, timing.guidance);
    }
    for (const auto& row : rows) render::writeTimeseriesRow(ts, row);
    if (!ts) throw OutputError("timeseries.csv: write failed (disk full?)");
    if (video) {
      const auto tv = Clock::now();
      try {
        video->addStep(render::roundTripThroughText(rows));
      } catch (const std::exception& e) {
        // The encoder died (a full disk, a killed ffmpeg): the outputs cannot be written.
        throw OutputError("--video " + r.video.path + ": " + e.what());
      }
      timing.render += secondsSince(tv);
    }
    progress.update(truth.t, r.duration_s);
    if (truth.t + s.Ts > r.duration_s + 1e-9) break;
    for (LawRun& run : runs) run.team.fly();
    const auto t0 = Clock::now();
    truth = source.advance(s.Ts);
    timing.traffic += secondsSince(t0);
    if (source.driveEnd() != DriveEnd::Running) {
      drive.end_reason = source.driveEnd() == DriveEnd::Arrived ? "arrived" : "teleported";
      break;
    }
  }
  return truth;
}

}  // namespace

std::string defaultNetworkPath() {
  const std::string path = common::resourcePath("urban.net.xml.gz", "STANDOFF_DEFAULT_NET");
  if (path.empty())
    throw InputError(
        "the bundled network was not found (it ships in share/standoff/ beside the standoff "
        "binary's folder); give --net, or set STANDOFF_DEFAULT_NET");
  return path;
}

void checkChaseRequest(const ChaseRequest& r) {
  // What the run checks, plus SUMO's own verdict on the inputs and the traffic start; an --osm
  // conversion and the check's trips go to a scratch folder, so nothing is left on disk.
  const ScratchDir scratch("check");
  const PreparedChase p = prepareChase(r, scratch.path());
  checkRunTraffic(r, p.inputs, scratch.path());
}

namespace {

nlohmann::json summaryJson(const ChaseRequest& r, const ResolvedInputs& in,
                           const TrafficSource& source, const TargetTruth& last,
                           const DriveStats& drive, const std::vector<LawRun>& runs,
                           const FaultOptions& fo) {
  const Scenario& s = r.scenario;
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
  summary["target"] = {
      {"id", source.targetId()},
      {"source", source.sourceName()},
      {"route_length_m", source.routeLengthM()},
      {"duration_s", last.t},
      {"mean_speed_mps",
       drive.speed_n ? nlohmann::json(drive.speed_sum / drive.speed_n) : nlohmann::json()},
      {"stops", drive.stops.stops()},
      {"end", drive.end_reason}};
  summary["warmup_s"] = s.warmup_s;
  nlohmann::json laws = nlohmann::json::object();
  for (const LawRun& run : runs) {
    nlohmann::json law = lawJson(run.metrics.result());
    if (const auto fault = run.faults.result()) law["fault"] = faultJson(*fault, fo);
    laws[lawName(run.team.law())] = law;
  }
  summary["guidance"] = laws;
  return summary;
}

std::unique_ptr<render::ChaseVideo> startVideo(const PreparedChase& p, const ChaseRequest& r,
                                               RunFolder& folder) {
  if (!p.video) return nullptr;
  // The video is encoded into the staging folder and published with the other outputs.
  render::RenderOptions ro = *p.video;
  ro.output_path = folder.staged("chase.mp4").string();
  const fs::path wanted = fs::absolute(r.video.path).lexically_normal();
  if (wanted != folder.dir() / "chase.mp4") folder.publishElsewhere("chase.mp4", wanted);
  std::vector<std::string> names;
  for (Law law : r.laws) names.push_back(lawName(law));
  try {
    return std::make_unique<render::ChaseVideo>(*p.inputs.network, ro, names, r.scenario.rd);
  } catch (const std::exception& e) {
    throw OutputError(std::string("--video: ") + e.what());
  }
}

}  // namespace

nlohmann::json runChase(const ChaseRequest& r) {
  Timing timing;
  const Scenario& s = r.scenario;
  PreparedChase p = prepareChase(r, "");
  ResolvedInputs& in = p.inputs;

  RunFolder folder(r.out_dir);
  const fs::path sumo_dir = folder.staged("sumo");
  std::error_code ec;
  fs::create_directories(sumo_dir, ec);
  if (ec) throw OutputError("--out " + r.out_dir + ": cannot write (" + ec.message() + ")");
  if (!r.osm.empty()) {
    // The conversion is cached in DIR/sumo; the run's own sumo/ (which replaces it) keeps it.
    const std::string name = fs::path(in.net_path).filename().string();
    folder.carryOver(in.net_path, "sumo/" + name);
    in.net_path = (sumo_dir / name).string();
  }
  common::writeFileAtomically(folder.staged("scenario.yaml").string(), scenarioToYaml(s));

  std::vector<std::string> generated_routes;
  std::unique_ptr<TrafficSource> source;
  auto t0 = Clock::now();
  try {
    source = makeTrafficSource(r, in, sumo_dir, generated_routes);
    source->start();
    if (r.notice && !source->targetNote().empty()) r.notice(source->targetNote());
  } catch (const TrafficInputError& e) {
    throw InputError(e.what());
  }
  timing.traffic += secondsSince(t0);

  // Every law starts from the same placement around the target's first position.
  const TargetTruth first = source->current();
  const auto placement =
      initialPlacement(first.position, s, deriveSeed(r.seed, SeedStream::Placement));
  const MetricsOptions mo{s.warmup_s, s.Ts, s.rd, s.v0, s.vmax, s.wmax};
  FaultOptions fo;
  fo.uav = s.fault_uav;
  fo.warmup_s = s.warmup_s;
  fo.rd = s.rd;
  std::vector<LawRun> runs;
  for (Law law : r.laws)
    runs.push_back(
        {Team(s, law, placement, r.seed), MetricsAccumulator(s.uavs, mo), FaultAccumulator(fo)});

  if (p.video && !in.network) throw InputError("--video needs a road network (give --net)");
  std::unique_ptr<render::ChaseVideo> video = startVideo(p, r, folder);
  std::ofstream ts(folder.staged("timeseries.csv"), std::ios::trunc);
  if (!ts) throw OutputError("--out " + r.out_dir + ": cannot write timeseries.csv");
  render::writeTimeseriesHeader(ts);
  DriveStats drive;
  const TargetTruth last = runLoop(r, *source, runs, ts, video.get(), drive, timing);
  const double sumo_end = source->targetDepartTime() + last.t + s.Ts;
  source->close();
  ts.close();
  if (!ts) throw OutputError("timeseries.csv: write failed (disk full?)");
  if (video) {
    const auto tv = Clock::now();
    try {
      video->finish();
    } catch (const std::exception& e) {
      throw OutputError("--video " + r.video.path + ": " + e.what());
    }
    timing.render += secondsSince(tv);
  }

  if (source->sourceName() != "trajectory" && !in.net_path.empty()) {
    // A TraCI server ran at its own step, not the configuration's or control.sumo_step_s.
    const double step_s = in.server_step_s > 0 ? in.server_step_s : in.sumo_step_s;
    ReplaySpec replay{in.net_path, in.user_additionals,  in.user_routes, step_s, in.sumo_begin_s,
                      sumo_end,    s.time_to_teleport_s, r.seed};
    for (const auto& g : generated_routes) replay.routes.push_back(g);
    if (r.target.empty()) {
      writeTargetRoute(sumo_dir / "target.rou.xml", *source);
      replay.routes.push_back((sumo_dir / "target.rou.xml").string());
    }
    writeReplayConfig(sumo_dir, replay);
  }

  double estimation_s = 0;
  for (const LawRun& run : runs) estimation_s += run.team.estimationSeconds();
  nlohmann::json summary = summaryJson(r, in, *source, last, drive, runs, fo);
  summary["network"]["path"] = folder.publishedPath(in.net_path);
  if (r.figures) {
    const auto tf = Clock::now();
    try {
      render::writeFigures(folder.staging().string(), folder.staged("figures").string());
    } catch (const std::exception& e) {
      summary["figures_error"] = e.what();
    }
    timing.render += secondsSince(tf);
  }
  summary["timing_s"] = {{"traffic", timing.traffic},
                         {"estimation", estimation_s},
                         {"guidance", timing.guidance},
                         {"render", timing.render},
                         {"total", secondsSince(timing.start)}};
  // A path or vehicle id that is not UTF-8 must not fail a finished run: JSON needs UTF-8.
  common::writeFileAtomically(
      folder.staged("summary.json").string(),
      summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  folder.commit();
  return summary;
}

}  // namespace standoff::cosim
