// `standoff render RUN_DIR`: the video (and figures) of a finished run, from its recorded outputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "cosim/errors.h"
#include "cosim/run_folder.h"
#include "cosim/scenario.h"
#include "cosim/video_seam.h"
#include "record/buildings.h"
#include "record/timeseries.h"
#include "record/traffic.h"
#include "render/chase_video.h"
#include "render/figures.h"
#include "sumo_net/road_network.h"

namespace standoff::app {
namespace {
namespace fs = std::filesystem;

struct RenderArgs {
  std::string run_dir;
  std::string out;
  std::string guidance = "both";
  std::string size = "1280x720";
  double fps = 30;
  double speed = 4;
  std::string frames_dir;
  bool whole_network = false;
  bool figures = false;
};

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A recorded file of the run: a regular file (a FIFO would block the read forever).
fs::path runFile(const fs::path& run_dir, const char* name) {
  const fs::path p = run_dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw BadInput(p.string() + ": missing or not a regular file (is " + run_dir.string() +
                   " a finished run?)");
  return p;
}

// The parts of summary.json the renderer uses, checked for shape so that a summary of another
// kind is refused by name instead of failing inside the JSON library.
struct RecordedRun {
  std::string net_path;
  std::vector<std::string> laws;  // the guidance laws the run flew
  std::string caption;            // as the live video had it
};

RecordedRun readSummary(const fs::path& run_dir) {
  const fs::path p = runFile(run_dir, "summary.json");
  std::ifstream in(p);
  if (!in) throw BadInput(p.string() + ": cannot open");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw BadInput(p.string() + ": not valid JSON (" + e.what() + ")");
  }
  const std::string where = p.string() + ": ";
  if (!summary.is_object()) throw BadInput(where + "not a run summary (expected a JSON object)");
  RecordedRun run;
  const auto network = summary.find("network");
  if (network == summary.end() || !network->is_object())
    throw BadInput(where + "key 'network' is missing or not an object");
  const auto path = network->find("path");
  if (path == network->end() || !path->is_string())
    throw BadInput(where + "key 'network.path' is missing or not a string");
  run.net_path = path->get<std::string>();
  const auto guidance = summary.find("guidance");
  if (guidance == summary.end() || !guidance->is_object())
    throw BadInput(where + "key 'guidance' is missing or not an object");
  for (const auto& item : guidance->items()) run.laws.push_back(item.key());
  const auto seed = summary.find("seed");
  const auto scenario = summary.find("scenario");
  if (seed != summary.end() && seed->is_number_unsigned() && scenario != summary.end() &&
      scenario->is_string())
    run.caption =
        cosim::videoCaption(fs::path(run.net_path).filename().string(),
                            seed->get<unsigned long long>(), scenario->get<std::string>());
  return run;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

int execute(const RenderArgs& a) {
  try {
    const fs::path dir(a.run_dir);
    if (!fs::is_directory(dir)) throw BadInput(a.run_dir + ": no such run directory");
    const RecordedRun run = readSummary(dir);
    std::vector<std::string> laws;
    if (a.guidance == "nmpc" || a.guidance == "lvfg")
      laws = {a.guidance};
    else if (a.guidance != "both")
      throw BadInput("--guidance '" + a.guidance + "': expected nmpc, lvfg or both");
    for (const std::string& law : laws)
      if (std::find(run.laws.begin(), run.laws.end(), law) == run.laws.end())
        throw BadInput("--guidance " + law +
                       ": the run did not fly it (it flew: " + joined(run.laws) + ")");
    const cosim::Scenario scenario = cosim::loadScenario(runFile(dir, "scenario.yaml").string());
    if (run.net_path.empty()) throw BadInput(a.run_dir + ": the run has no road network to draw");
    const sumo_net::RoadNetwork network = sumo_net::loadRoadNetwork(run.net_path);
    const auto rows = record::readTimeseries(runFile(dir, "timeseries.csv").string());
    // The vehicles around the target; a run recorded before traffic.csv existed has none.
    std::vector<record::TrafficRow> traffic;
    if (std::filesystem::exists(dir / "traffic.csv"))
      traffic = record::readTraffic((dir / "traffic.csv").string());
    std::vector<record::SignalRow> signals;
    if (std::filesystem::exists(dir / "signals.csv"))
      signals = record::readSignals((dir / "signals.csv").string());
    // radar.occlusion's buildings; a run without them (or recorded before) draws none.
    std::vector<std::vector<Eigen::Vector2d>> buildings;
    if (std::filesystem::exists(dir / "buildings.csv"))
      for (const record::BuildingRecord& b :
           record::readBuildings((dir / "buildings.csv").string())) {
        std::vector<Eigen::Vector2d> footprint;
        for (const auto& [x, y] : b.footprint) footprint.emplace_back(x, y);
        buildings.push_back(std::move(footprint));
      }

    render::RenderOptions o;
    o.output_path = a.out.empty() ? (dir / "chase.mp4").string() : a.out;
    try {
      // The run's own recordings (timeseries.csv, ...) and non-files are never overwritten.
      cosim::checkOutputFile(o.output_path, "--out", cosim::videoFileExtensions(), a.run_dir);
      if (!a.frames_dir.empty()) cosim::checkOutputDirectory(a.frames_dir, "--frames");
    } catch (const cosim::InputError& e) {
      throw BadInput(e.what());
    }
    if (std::sscanf(a.size.c_str(), "%dx%d", &o.width, &o.height) != 2)
      throw BadInput("--size '" + a.size + "': expected WIDTHxHEIGHT");
    o.fps = a.fps;
    o.speed = a.speed;
    o.frames_dir = a.frames_dir;
    if (a.whole_network) o.camera = render::CameraMode::kWholeNetwork;
    o.caption = run.caption;
    o.buildings = std::move(buildings);
    if (const std::string bad = o.validate(); !bad.empty()) throw BadInput(bad);
    if (rows.empty()) throw BadInput(a.run_dir + "/timeseries.csv: no rows to render");
    // A recording with non-finite or absurd positions (a diverged or edited file) would draw
    // an empty or meaningless video: refuse it by its row.
    for (size_t i = 0; i < rows.size(); ++i) {
      const record::TimeseriesRow& row = rows[i];
      for (const double v : {row.t, row.x, row.y, row.target_x, row.target_y})
        if (!std::isfinite(v) || std::fabs(v) > 1e9)
          throw BadInput(a.run_dir + "/timeseries.csv: data row " + std::to_string(i + 1) +
                         " (t, x, y, target_x, target_y) is not finite or beyond 1e9");
    }
    double t_min = rows.front().t, t_max = rows.front().t;
    for (const auto& row : rows) {
      t_min = std::min(t_min, row.t);
      t_max = std::max(t_max, row.t);
    }
    // A zero-length recording still makes one frame; the bound is on too many frames.
    if (const std::string bad = o.validateFrameCount(std::max(t_max - t_min, o.frameInterval_s()));
        !bad.empty())
      throw BadInput(bad);
    render::renderRecording(network, rows, o, scenario.standoff.rd, laws, nullptr, traffic,
                            signals);
    std::fprintf(stderr, "standoff: wrote %s\n", o.output_path.c_str());
    if (a.figures) {
      render::writeFigures(a.run_dir, (dir / "figures").string());
      std::fprintf(stderr, "standoff: figures in %s\n", (dir / "figures").c_str());
    }
    return kExitOk;
  } catch (const BadInput& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    // Unreadable recordings, networks and scenarios are all input problems here.
    printError(e.what());
    return kExitBadInput;
  }
}

}  // namespace

Action addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render", "re-render a finished run's video from its recorded outputs");
  cmd->add_option("RUN_DIR", args->run_dir, "the output directory of a `standoff run`")->required();
  cmd->add_option("--out", args->out, "video path (default RUN_DIR/chase.mp4)");
  cmd->add_option("--guidance", args->guidance, "nmpc, lvfg or both (side by side)")
      ->capture_default_str();
  cmd->add_option("--size", args->size, "frame size WxH")->capture_default_str();
  cmd->add_option("--fps", args->fps, "frames per second")->capture_default_str();
  cmd->add_option("--speed", args->speed, "simulated seconds per video second")
      ->capture_default_str();
  cmd->add_option("--frames", args->frames_dir,
                  "also write every frame as PNG into this directory");
  cmd->add_flag("--whole-network", args->whole_network,
                "show the whole network instead of following the target");
  cmd->add_flag("--figures", args->figures, "also write the paper's figures into RUN_DIR/figures");
  return [args] { return execute(*args); };
}

}  // namespace standoff::app
