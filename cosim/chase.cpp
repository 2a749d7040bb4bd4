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
#include "common/stopwatch.h"
#include "cosim/chase_loop.h"
#include "cosim/drive_stats.h"
#include "cosim/fault_metrics.h"
#include "cosim/fcd_observer.h"
#include "cosim/geo_tracks_observer.h"
#include "cosim/interrupt.h"
#include "cosim/metrics.h"
#include "cosim/metrics_observer.h"
#include "cosim/placement.h"
#include "cosim/replay_files.h"
#include "cosim/run_buildings.h"
#include "cosim/run_folder.h"
#include "cosim/run_inputs.h"
#include "cosim/run_progress.h"
#include "cosim/run_road_map.h"
#include "cosim/run_signals.h"
#include "cosim/scratch_dir.h"
#include "cosim/seeds.h"
#include "cosim/summary_json.h"
#include "cosim/sumo_gui.h"
#include "cosim/team.h"
#include "cosim/traffic_source.h"
#include "cosim/traffic_start_check.h"
#include "record/buildings.h"
#include "record/timeseries.h"
#include "record/traffic.h"
#include "sumo_net/road_network.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

using Clock = common::SteadyClock;
using common::secondsSince;

// The ages of the newest message the agent holds from each slot, "-" for itself: "-;1;9".
std::string partnerAges(const UavAgent& agent, int team_size) {
  std::string out;
  for (int j = 0; j < team_size; ++j) {
    if (j) out += ';';
    out += j == agent.id() ? "-" : std::to_string(agent.teamView().ageSteps(j));
  }
  return out;
}

record::TimeseriesRow makeRow(const std::string& law, double t, const UavAgent& agent,
                              const AgentDecision& d, const TargetTruth& truth, const Scenario& s,
                              double gap_rad, bool lost) {
  record::TimeseriesRow row;
  const auto& x = agent.state();
  row.guidance = law;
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
  row.standoff_error_m = std::fabs((x.head<2>() - truth.position).norm() - s.standoff.rd);
  row.phase_deg = gap_rad * 180.0 / M_PI;
  row.solve_us = lost ? 0 : d.solve_us;
  row.iterations = lost ? 0 : d.iterations;
  if (!lost) row.solve_status = guidance::toString(d.status);
  row.target_heading = truth.heading_rad;
  if (!lost) row.ground_speed = agent.groundVelocity().norm();
  row.wind_x = agent.wind().x();
  row.wind_y = agent.wind().y();
  row.lost = lost;
  // A lost UAV's row holds where it was lost; what it measured, solved or believed is no longer
  // news, so those columns stay at their "none" values.
  row.measured = !lost && agent.measuredThisStep();
  row.blocked = !lost && agent.blockedThisStep();
  if (!lost) {
    row.team_n = agent.teamView().size();
    row.partner_age_steps = partnerAges(agent, s.uav.count);
  }
  return row;
}

// What runChase knows once every input is checked, before it touches the disk.
struct PreparedChase {
  ResolvedInputs inputs;
  // The road tracker's map (tracking.model = road and a network known before the run starts).
  std::shared_ptr<const tracking::RoadMap> road_map;
  RunBuildings buildings;  // radar.occlusion's buildings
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
    checkOutputFile(r.video.path, "--video", videoFileExtensions(), r.out_dir);
    if (!r.video.frames_dir.empty()) checkOutputDirectory(r.video.frames_dir, "--frames");
    if (!r.renderer.check_video || !r.renderer.start_video)
      throw InputError("--video: this program has no video renderer");
    if (const std::string bad = r.renderer.check_video(r.video, r.duration_s); !bad.empty())
      throw InputError("--video: " + bad);
  }
  p.inputs = resolveInputs(r, osm_cache_dir);
  p.road_map = runRoadMap(r.scenario, p.inputs);
  if (r.notice && !p.inputs.target_note.empty()) r.notice(p.inputs.target_note);
  p.buildings = runBuildings(r, p.inputs, osm_cache_dir);
  if (r.notice && !p.buildings.note.empty()) r.notice(p.buildings.note);
  // A TraCI server's network is known only after the handshake (runChase checks it then).
  if (!r.video.path.empty() && !p.inputs.network && r.traci.empty())
    throw InputError("--video needs a road network (give --net with --trajectory)");
  return p;
}

// The run's record: timeseries.csv rows, and the live video drawn from the same rows.
class RecordObserver : public ChaseObserver {
 public:
  // geo: the network's projection (null when it has none): the rows get lon/lat columns.
  RecordObserver(const ChaseRequest& r, std::ostream& ts, std::ostream& traffic,
                 std::ostream& signals, LiveVideo* video, const sumo_net::GeoProjection* geo)
      : request_(r), ts_(ts), traffic_(traffic), signals_(signals), video_(video), geo_(geo) {}
  void onStep(const ChaseStep& step) override {
    const auto t_rows = Clock::now();
    rows_.clear();
    for (const LawStep& law : step.laws) {
      const Team& team = law.team;
      for (int i = 0; i < team.size(); ++i) {
        // phase_deg: the gap to the next slot still flying (0 for a lone survivor).
        int next = (i + 1) % team.size();
        while (next != i && law.samples[next].lost) next = (next + 1) % team.size();
        const double gap =
            slotGap(step.truth.position, law.samples[i].position, law.samples[next].position);
        rows_.push_back(makeRow(team.name(), step.truth.t, team.agent(i), law.decisions[i],
                                step.truth, request_.scenario, gap, law.samples[i].lost));
        if (geo_) addLonLat(rows_.back(), law.decisions[i].has_estimate);
      }
    }
    const record::TimeseriesLayout layout{geo_ != nullptr};
    for (const auto& row : rows_) record::writeTimeseriesRow(ts_, row, layout);
    if (!ts_) throw OutputError("timeseries.csv: write failed (disk full?)");
    std::vector<record::TrafficRow>& vehicles = traffic_rows_.vehicles;
    vehicles.resize(step.traffic.size());
    for (size_t i = 0; i < step.traffic.size(); ++i) {
      const NearbyVehicle& v = step.traffic[i];
      record::TrafficRow& row = vehicles[i];
      row.t = step.truth.t;
      row.id = v.id;
      row.x = v.position.x(), row.y = v.position.y();
      row.heading = v.heading_rad;
      row.length_m = v.length_m;
      record::writeTrafficRow(traffic_, row);
    }
    if (!traffic_) throw OutputError("traffic.csv: write failed (disk full?)");
    std::vector<record::SignalRow>& signals = traffic_rows_.signals;
    signals.resize(step.signals.size());
    for (size_t i = 0; i < step.signals.size(); ++i) {
      signals[i].t = step.truth.t;
      signals[i].tls = step.signals[i].tls;
      signals[i].state = step.signals[i].state;
      record::writeSignalRow(signals_, signals[i]);
    }
    if (!signals_) throw OutputError("signals.csv: write failed (disk full?)");
    recording_s_ += secondsSince(t_rows);
    if (!video_) return;
    const auto tv = Clock::now();
    try {
      video_->addStep(rows_, traffic_rows_);
    } catch (const std::exception& e) {
      // The encoder died (a full disk, a killed ffmpeg): the outputs cannot be written.
      throw OutputError("--video " + request_.video.path + ": " + e.what());
    }
    render_s_ += secondsSince(tv);
  }
  double renderSeconds() const { return render_s_; }
  double recordingSeconds() const { return recording_s_; }

 private:
  void addLonLat(record::TimeseriesRow& row, bool has_estimate) const {
    const auto put = [this](double x, double y, double& lon, double& lat) {
      const Eigen::Vector2d g = geo_->lonLat({x, y});
      lon = g.x(), lat = g.y();
    };
    put(row.x, row.y, row.lon, row.lat);
    put(row.target_x, row.target_y, row.target_lon, row.target_lat);
    if (has_estimate) put(row.est_x, row.est_y, row.est_lon, row.est_lat);
  }

  const ChaseRequest& request_;
  std::ostream& ts_;
  std::ostream& traffic_;
  std::ostream& signals_;
  LiveVideo* video_;
  const sumo_net::GeoProjection* geo_;
  record::StepTraffic traffic_rows_;
  std::vector<record::TimeseriesRow> rows_;
  double render_s_ = 0;
  double recording_s_ = 0;
};

// What the drive was like, for the summary's "target" object.
class DriveObserver : public ChaseObserver {
 public:
  void onStep(const ChaseStep& step) override {
    stops_.add(step.truth.speed_mps);
    speed_sum_ += step.truth.speed_mps;
    ++speed_n_;
  }
  int stops() const { return stops_.stops(); }
  std::optional<double> meanSpeed() const {
    return speed_n_ ? std::optional<double>(speed_sum_ / speed_n_) : std::nullopt;
  }

 private:
  StopCounter stops_;
  double speed_sum_ = 0;
  int speed_n_ = 0;
};

// Progress on stderr (cosim/run_progress.h); ends its line however the run ends.
class ProgressObserver : public ChaseObserver {
 public:
  ProgressObserver(bool enabled, double duration_s) : progress_(enabled), duration_s_(duration_s) {}
  ~ProgressObserver() override { progress_.done(); }
  void onStep(const ChaseStep& step) override { progress_.update(step.truth.t, duration_s_); }

 private:
  Progress progress_;
  double duration_s_;
};

// Wall time per part of the run, for summary.json's timing_s.
struct Timing {
  Clock::time_point start = Clock::now();
  // startup: checking the inputs, reading the network and building the road map, preparing
  // the output folder (not SUMO's own start: that is traffic); recording: timeseries.csv and
  // the replay files.
  double startup = 0, traffic = 0, guidance = 0, recording = 0, render = 0;
};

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
                           const TrafficSource& source, const ChaseLoopResult& loop,
                           const DriveObserver& drive, const std::vector<Team>& teams,
                           const MetricsObserver& measured) {
  const Scenario& s = r.scenario;
  nlohmann::json summary;
  summary["schema"] = "standoff.summary.v1";
  summary["seed"] = r.seed;
  summary["version"] = STANDOFF_VERSION;
  summary["scenario"] = s.name;
  summary["uavs"] = s.uav.count;
  nlohmann::json net = {{"path", in.net_path}, {"edges", 0}, {"boundary_m", {0, 0, 0, 0}}};
  if (in.network) {
    net["edges"] = in.network->nonInternalEdgeCount();
    const auto& b = in.network->boundary_m;
    net["boundary_m"] = {b[0], b[1], b[2], b[3]};
  }
  // Whether the run has lon/lat (timeseries.csv's geo columns, tracks.geojson).
  net["geo_referenced"] = in.geo != nullptr;
  summary["network"] = net;
  summary["target"] = {
      {"id", source.targetId()},
      {"source", source.sourceName()},
      {"route_length_m", source.routeLengthM()},
      {"duration_s", loop.last.t},
      {"mean_speed_mps", drive.meanSpeed() ? nlohmann::json(*drive.meanSpeed()) : nlohmann::json()},
      {"stops", drive.stops()},
      {"end", loop.end_reason}};
  summary["warmup_s"] = s.control.warmup_s;
  nlohmann::json laws = nlohmann::json::object();
  for (size_t l = 0; l < teams.size(); ++l) {
    nlohmann::json law = lawJson(measured.metrics(l).result());
    if (const auto fault = measured.faults(l).result())
      law["fault"] = faultJson(*fault, measured.faultOptions());
    laws[teams[l].name()] = law;
  }
  summary["guidance"] = laws;
  return summary;
}

// DIR/buildings.csv: radar.occlusion's buildings, which `standoff render` draws again.
void writeBuildingsFile(const tracking::BuildingMap& map, RunFolder& folder) {
  std::vector<record::BuildingRecord> records;
  records.reserve(map.size());
  for (const tracking::Building& b : map.buildings()) {
    record::BuildingRecord r{b.height_m, {}};
    for (const Eigen::Vector2d& p : b.footprint) r.footprint.emplace_back(p.x(), p.y());
    records.push_back(std::move(r));
  }
  std::ostringstream text;
  record::writeBuildings(text, records);
  common::writeFileAtomically(folder.staged("buildings.csv").string(), text.str());
}

std::unique_ptr<LiveVideo> startVideo(const PreparedChase& p, const ChaseRequest& r,
                                      RunFolder& folder) {
  if (r.video.path.empty()) return nullptr;
  // The video is encoded into the staging folder and published with the other outputs.
  const fs::path wanted = fs::absolute(r.video.path).lexically_normal();
  if (wanted != folder.dir() / "chase.mp4") folder.publishElsewhere("chase.mp4", wanted);
  std::vector<std::string> names;
  for (Law law : r.laws) names.push_back(lawName(law));
  VideoRequest request = r.video;
  request.caption =
      videoCaption(fs::path(p.inputs.net_path).filename().string(), r.seed, r.scenario.name);
  if (p.buildings.map)
    for (const tracking::Building& b : p.buildings.map->buildings())
      request.buildings.push_back(b.footprint);
  try {
    return r.renderer.start_video(*p.inputs.network, request, folder.staged("chase.mp4").string(),
                                  names, r.scenario.standoff.rd);
  } catch (const std::exception& e) {
    throw OutputError(std::string("--video: ") + e.what());
  }
}

}  // namespace

namespace {

// DIR/sumo as the run starts: the staged folder, holding a cached --osm conversion.
fs::path startSumoFolder(const ChaseRequest& r, ResolvedInputs& in, RunFolder& folder) {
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
  return sumo_dir;
}

std::unique_ptr<TrafficSource> startTraffic(const ChaseRequest& r, ResolvedInputs& in,
                                            const fs::path& sumo_dir,
                                            std::vector<std::string>& generated_routes) {
  std::unique_ptr<TrafficSource> source;
  try {
    source = makeTrafficSource(r, in, sumo_dir, generated_routes);
    source->start();
    if (r.notice && !source->targetNote().empty()) r.notice(source->targetNote());
  } catch (const TrafficInputError& e) {
    throw InputError(e.what());
  } catch (const SimulationError& e) {
    // A batch's first run is its preflight: what SUMO refuses before the chase is bad input.
    if (r.traffic_start_is_input) throw InputError(trafficStartRefusal(e).what());
    throw;
  }
  return source;
}

// One of the run's record files (`name` inside the staging folder), opened for writing: the run
// checked DIR beforehand, so a failure here is an output failure (exit 4).
std::ofstream openRecordFile(const fs::path& staging, const std::string& name,
                             const ChaseRequest& r) {
  std::ofstream file(staging / name, std::ios::trunc);
  if (!file) throw OutputError("--out " + r.out_dir + ": cannot write " + name);
  return file;
}

void closeRecordFile(std::ofstream& file, const std::string& name) {
  file.close();
  if (!file) throw OutputError(name + ": write failed (disk full?)");
}

// The SUMO step the traffic ran at: a TraCI server's own, else control.sumo_step_s (or the
// configuration's).
double sumoStepLength(const ResolvedInputs& in) {
  return in.server_step_s > 0 ? in.server_step_s : in.sumo_step_s;
}

// DIR/sumo/run.sumocfg and the target's route: plain `sumo -c` replays the traffic.
void writeReplay(const ChaseRequest& r, const ResolvedInputs& in, const TrafficSource& source,
                 const fs::path& sumo_dir, const std::vector<std::string>& generated_routes,
                 double sumo_end) {
  if (source.sourceName() == "trajectory" || in.net_path.empty()) return;
  const double step_s = sumoStepLength(in);
  ReplaySpec replay{in.net_path,
                    in.user_additionals,
                    in.user_routes,
                    step_s,
                    in.sumo_begin_s,
                    sumo_end,
                    r.scenario.traffic.time_to_teleport_s,
                    r.seed};
  for (const auto& g : generated_routes) replay.routes.push_back(g);
  if (r.target.empty()) {
    writeTargetRoute(sumo_dir / "target.rou.xml", source);
    replay.routes.push_back((sumo_dir / "target.rou.xml").string());
  }
  writeReplayConfig(sumo_dir, replay);
}

void finishVideo(const ChaseRequest& r, LiveVideo* video, Timing& timing) {
  if (!video) return;
  const auto tv = Clock::now();
  try {
    video->finish();
  } catch (const std::exception& e) {
    throw OutputError("--video " + r.video.path + ": " + e.what());
  }
  timing.render += secondsSince(tv);
}

// The figures are an extra: when they cannot be drawn the run still succeeds, and says why.
void drawFigures(const ChaseRequest& r, const RunFolder& folder, nlohmann::json& summary,
                 Timing& timing) {
  if (!r.figures) return;
  const auto tf = Clock::now();
  try {
    if (!r.renderer.write_figures) throw std::runtime_error("this program draws no figures");
    r.renderer.write_figures(folder.staging().string(), folder.staged("figures").string());
  } catch (const std::exception& e) {
    summary["figures_error"] = e.what();
  }
  timing.render += secondsSince(tf);
}

}  // namespace

// Everything a chase holds between its start and its end, in the order it is made (and so
// unmade in reverse: the observers before the files they write, the traffic before the folder).
struct ChaseSession::State {
  explicit State(const ChaseRequest& request) : r(request) {}

  const ChaseRequest& r;
  Timing timing;
  PreparedChase p;
  std::optional<RunFolder> folder;
  fs::path sumo_dir;
  std::vector<std::string> generated_routes;
  std::unique_ptr<TrafficSource> source;
  TrackerModel tracker = TrackerModel::Singer;
  std::shared_ptr<const tracking::RoadSignals> signals;
  std::vector<Team> teams;
  std::unique_ptr<LiveVideo> video;
  std::ofstream ts, fcd_file, traffic, signals_file;
  std::optional<MetricsObserver> measured;
  std::optional<RecordObserver> record;
  std::optional<FcdObserver> fcd;
  DriveObserver drive;
  std::optional<GeoTracksObserver> geo_tracks;
  std::optional<ProgressObserver> progress;
  std::unique_ptr<ChaseObserver> gui;
  std::vector<ChaseObserver*> observers;
  std::optional<ChaseLoop> loop;
};

ChaseSession::ChaseSession(const ChaseRequest& r) : state_(std::make_unique<State>(r)) {
  State& st = *state_;
  Timing& timing = st.timing;
  const Scenario& s = r.scenario;
  st.p = prepareChase(r, r.osm_cache_dir);
  ResolvedInputs& in = st.p.inputs;
  RunFolder& folder = st.folder.emplace(r.out_dir);
  st.sumo_dir = startSumoFolder(r, in, folder);
  common::writeFileAtomically(folder.staged("scenario.yaml").string(), scenarioToYaml(s));

  timing.startup += secondsSince(timing.start);
  auto t0 = Clock::now();
  st.source = startTraffic(r, in, st.sumo_dir, st.generated_routes);
  TrafficSource& source = *st.source;
  timing.traffic += secondsSince(t0);
  // Every law starts from the same placement around the target's first position.
  const auto placement =
      initialPlacement(source.current().position, s, deriveSeed(r.seed, SeedStream::Placement));
  // A TraCI server's network is known only now.
  const auto t_map = Clock::now();
  if (!st.p.road_map) st.p.road_map = runRoadMap(s, in);
  st.tracker = flownTrackerModel(s.tracker.model, st.p.road_map != nullptr);
  const std::string tracking_note = trackerFallbackNote(s.tracker.model, st.tracker);
  if (r.notice && !tracking_note.empty()) r.notice(tracking_note);
  st.signals = runSignals(s, st.tracker == TrackerModel::Road ? st.p.road_map.get() : nullptr,
                          source.signalFacts());
  timing.startup += secondsSince(t_map);
  st.teams.reserve(r.laws.size() + r.external_laws.size());
  for (Law law : r.laws)
    st.teams.emplace_back(s, law, placement, r.seed, st.p.road_map, st.signals);
  for (const ExternalLaw& law : r.external_laws)
    st.teams.emplace_back(s, law, placement, r.seed, st.p.road_map, st.signals);
  for (Team& team : st.teams) team.setBuildings(st.p.buildings.map);

  if (!r.video.path.empty() && !in.network)
    throw InputError("--video needs a road network (give --net)");
  st.video = startVideo(st.p, r, folder);
  if (st.p.buildings.map) writeBuildingsFile(*st.p.buildings.map, folder);
  st.ts = openRecordFile(folder.staging(), "timeseries.csv", r);
  record::writeTimeseriesHeader(st.ts, record::TimeseriesLayout{in.geo != nullptr});
  st.fcd_file = openRecordFile(folder.staging(), "sumo/fcd.xml", r);
  st.measured.emplace(s, st.teams.size());
  st.traffic = openRecordFile(folder.staging(), "traffic.csv", r);
  record::writeTrafficHeader(st.traffic);
  st.signals_file = openRecordFile(folder.staging(), "signals.csv", r);
  record::writeSignalsHeader(st.signals_file);
  st.record.emplace(r, st.ts, st.traffic, st.signals_file, st.video.get(), in.geo.get());
  // SUMO's own --fcd-output labels the state after a step with that step's start.
  const double sumo_step_s = source.sourceName() == "trajectory" ? 0.0 : sumoStepLength(in);
  st.fcd.emplace(st.fcd_file, source.targetId(), source.targetDepartTime() - sumo_step_s);
  if (in.geo)
    st.geo_tracks.emplace(*in.geo, source.targetId(), s.control.Ts,
                          static_cast<int>(std::ceil(r.duration_s / s.control.Ts)));
  st.progress.emplace(r.progress, r.duration_s);
  st.observers = {&*st.measured, &*st.record, &*st.fcd, &st.drive, &*st.progress};
  if (st.geo_tracks) st.observers.push_back(&*st.geo_tracks);
  st.gui = r.sumo_gui ? makeSumoGuiOverlay(s.standoff.rd, source.targetId()) : nullptr;
  if (st.gui) st.observers.push_back(st.gui.get());
  const ChaseLoopOptions options{
      s.control.Ts, r.duration_s,
      r.interrupted ? r.interrupted : std::function<bool()>(runInterrupted)};
  st.loop.emplace(source, st.teams, options, st.observers);
}

ChaseSession::~ChaseSession() = default;

ChaseLoop& ChaseSession::loop() { return *state_->loop; }
const std::vector<Team>& ChaseSession::teams() const { return state_->teams; }

nlohmann::json ChaseSession::finish() {
  State& st = *state_;
  const ChaseRequest& r = st.r;
  const Scenario& s = r.scenario;
  ResolvedInputs& in = st.p.inputs;
  RunFolder& folder = *st.folder;
  Timing& timing = st.timing;
  TrafficSource& source = *st.source;
  const ChaseLoopResult& loop = st.loop->result();
  st.progress.reset();  // ends its line
  st.fcd->finish();
  closeRecordFile(st.fcd_file, "sumo/fcd.xml");
  timing.traffic += loop.traffic_s;
  timing.guidance += loop.guidance_s;
  timing.render += st.record->renderSeconds();
  timing.recording += st.record->recordingSeconds();
  const double sumo_end = source.targetDepartTime() + loop.last.t + s.control.Ts;
  source.close();
  closeRecordFile(st.ts, "timeseries.csv");
  closeRecordFile(st.traffic, "traffic.csv");
  closeRecordFile(st.signals_file, "signals.csv");
  finishVideo(r, st.video.get(), timing);
  const auto t_replay = Clock::now();
  writeReplay(r, in, source, st.sumo_dir, st.generated_routes, sumo_end);
  if (st.geo_tracks)
    common::writeFileAtomically(folder.staged("tracks.geojson").string(), st.geo_tracks->geojson());
  timing.recording += secondsSince(t_replay);

  double estimation_s = 0;
  for (const Team& team : st.teams) estimation_s += team.estimationSeconds();
  nlohmann::json summary = summaryJson(r, in, source, loop, st.drive, st.teams, *st.measured);
  summary["network"]["path"] = folder.publishedPath(in.net_path);
  summary["tracking_model"] = trackerModelName(st.tracker);
  // The traffic lights the road prediction knew (0: none, or tracking.signals off); null when
  // the UAVs flew another tracker.
  summary["tracking_signals"] = st.tracker == TrackerModel::Road
                                    ? nlohmann::json(st.signals ? st.signals->programCount() : 0)
                                    : nlohmann::json(nullptr);
  // radar.occlusion's buildings: where they came from and how many; null without occlusion.
  summary["buildings"] = st.p.buildings.map ? nlohmann::json{{"source", st.p.buildings.source},
                                                             {"count", st.p.buildings.map->size()}}
                                            : nlohmann::json(nullptr);
  drawFigures(r, folder, summary, timing);
  summary["timing_s"] = {{"startup", timing.startup},          {"traffic", timing.traffic},
                         {"estimation", estimation_s},         {"guidance", timing.guidance},
                         {"recording", timing.recording},      {"render", timing.render},
                         {"total", secondsSince(timing.start)}};
  // A path or vehicle id that is not UTF-8 must not fail a finished run: JSON needs UTF-8.
  common::writeFileAtomically(
      folder.staged("summary.json").string(),
      summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  folder.commit();
  return summary;
}

nlohmann::json runChase(const ChaseRequest& r) {
  ChaseSession session(r);
  ChaseLoop& loop = session.loop();
  do loop.perceive();
  while (loop.finishStep());
  return session.finish();
}

}  // namespace standoff::cosim
