// `standoff run`: one chase.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "app/scenario_name.h"
#include "app/video_renderer.h"
#include "cosim/chase.h"
#include "cosim/interrupt.h"
#include "cosim/seed_text.h"
#include "cosim/traffic_source.h"

namespace standoff::app {
namespace {

struct RunArgs {
  cosim::ChaseRequest request;
  std::string guidance = "both";
  std::string config;
  std::string seed = "1";
  std::vector<std::string> sets;
  std::string size = "1280x720";
  int uavs = 0;
  bool check_only = false;
  bool help_scenario = false;
  CLI::Option* video_option = nullptr;
  CLI::Option* uavs_option = nullptr;
};

bool parseSize(const std::string& text, int& w, int& h) {
  return std::sscanf(text.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0;
}

// A metric for the closing line; a null one (no finite value) must not abort a finished run.
std::string metricText(const nlohmann::json& law, const char* key, int decimals) {
  const auto it = law.find(key);
  if (it == law.end() || !it->is_number()) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, it->get<double>());
  return text;
}

int execute(RunArgs& a) {
  if (a.help_scenario) {
    std::fputs(cosim::scenarioKeyTable().c_str(), stdout);
    return kExitOk;
  }
  cosim::ChaseRequest& r = a.request;
  // From the first moment of a run, Ctrl-C / SIGTERM end it with 130 and DIR as it was (the loop
  // polls the flag; SUMO's start-up finishes first). A --check just ends.
  if (!a.check_only) cosim::installInterruptHandlers();
  try {
    if (a.guidance == "both")
      r.laws = {cosim::Law::Nmpc, cosim::Law::Lvfg};
    else if (a.guidance == "nmpc")
      r.laws = {cosim::Law::Nmpc};
    else if (a.guidance == "lvfg")
      r.laws = {cosim::Law::Lvfg};
    else
      throw cosim::InputError("--guidance '" + a.guidance + "': expected nmpc, lvfg or both");

    const auto seed = cosim::parseSeedText(a.seed);
    if (!seed) throw cosim::InputError(cosim::seedTextProblem("--seed", a.seed));
    r.seed = *seed;
    if (!a.config.empty()) {
      std::string path;
      try {
        path = resolveScenarioArgument(a.config, "--config");  // a file, or a shipped name
      } catch (const std::invalid_argument& e) {
        throw cosim::InputError(e.what());
      }
      r.scenario = cosim::loadScenario(path);
    }
    for (const std::string& s : a.sets) cosim::applyOverride(r.scenario, s);
    if (a.uavs_option->count()) r.scenario.uav.count = a.uavs;
    if (r.out_dir.empty()) r.out_dir = "out/run-" + std::to_string(r.seed);
    // Checked whether or not a video is asked for: a typo must not pass silently.
    if (!parseSize(a.size, r.video.width, r.video.height))
      throw cosim::InputError("--size '" + a.size + "': expected WIDTHxHEIGHT, e.g. 1280x720");
    if (a.video_option->count() && r.video.path.empty())
      r.video.path = (std::filesystem::path(r.out_dir) / "chase.mp4").string();
    r.notice = [](const std::string& note) {
      std::fprintf(stderr, "standoff: %s\n", note.c_str());
    };
    r.renderer = chaseRenderer();
    if (a.check_only) {
      cosim::checkChaseRequest(r);
      return kExitOk;
    }
    const nlohmann::json summary = cosim::runChase(r);
    std::fprintf(stderr,
                 "standoff: outputs in %s (summary.json, timeseries.csv, scenario.yaml%s)\n",
                 r.out_dir.c_str(), r.video.path.empty() ? "" : ", chase.mp4");
    if (summary.contains("figures_error"))
      std::fprintf(stderr, "standoff: figures not written: %s\n",
                   summary["figures_error"].get<std::string>().c_str());
    for (const auto& [law, m] : summary["guidance"].items())
      std::fprintf(stderr,
                   "standoff: %-4s mean standoff error %s m, phase error %s deg, min "
                   "separation %s m\n",
                   law.c_str(), metricText(m, "mean_standoff_error_m", 2).c_str(),
                   metricText(m, "mean_phase_error_deg", 2).c_str(),
                   metricText(m, "min_separation_m", 0).c_str());
    return kExitOk;
  } catch (const cosim::ScenarioError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const cosim::InputError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const cosim::SimulationError& e) {
    printError(e.what());
    return kExitSimulationFailed;
  } catch (const cosim::OutputError& e) {
    printError(e.what());
    return kExitOutputFailed;
  } catch (const cosim::Interrupted&) {
    printError("interrupted; the output folder is left as it was");
    return kExitInterrupted;
  }
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  cosim::ChaseRequest& r = args->request;
  CLI::App* run = app.add_subcommand("run", "one chase: SUMO drives the target car, UAVs track it");
  run->add_option("-n,--net,--net-file", r.net,
                  "SUMO network (.net.xml or .net.xml.gz); default: the bundled urban network");
  run->add_option("-c,--sumocfg,--configuration-file", r.sumocfg,
                  "SUMO configuration (network + routes); its routes are the background traffic");
  run->add_option("--osm", r.osm,
                  "OpenStreetMap file, converted with netconvert (cached in the output dir)");
  run->add_option("--osm-typemap", r.osm_typemaps,
                  "netconvert typemap read after SUMO's default one for --osm, e.g. to keep "
                  "highway=raceway (repeatable)");
  run->add_option("--trajectory", r.trajectory,
                  "replay a target trajectory CSV (t,x,y[,speed,heading]) instead of SUMO");
  run->add_option("--traci", r.traci,
                  "attach to a running SUMO server HOST:PORT instead of embedded libsumo");
  run->add_flag("--sumo-gui", r.sumo_gui,
                "run the traffic in sumo-gui (started by standoff), with the UAVs, the estimate "
                "and the standoff circle drawn into it; needs a display");
  run->add_option("--traci-timeout", r.traci_timeout_s,
                  "seconds a --traci server may leave a request unanswered before the run fails "
                  "(0 = wait forever)")
      ->capture_default_str();
  run->add_option("--target", r.target,
                  "follow this existing vehicle (default: a new car on a random route)");
  run->add_option("--seed", args->seed,
                  "seeds everything: SUMO, the route, sensor noise, placement")
      ->type_name("UINT64")
      ->capture_default_str();
  run->add_option("--duration", r.duration_s, "simulated seconds")->capture_default_str();
  run->add_option("--guidance", args->guidance, "nmpc, lvfg or both")->capture_default_str();
  args->uavs_option =
      run->add_option("--uavs", args->uavs, "team size (>= 2), default from the scenario (2)");
  run->add_option("--config", args->config,
                  "scenario YAML, or a shipped scenario by name (default, paper); default: Table 1 "
                  "with hard actuator limits");
  run->add_option("--set", args->sets, "override one scenario key, KEY=VALUE (repeatable)");
  run->add_flag(
      "--help-scenario", args->help_scenario,
      "list every scenario key with its default, range or choices and meaning, then exit");
  run->add_option("--out", r.out_dir, "output directory (default out/run-<seed>)");
  args->video_option =
      run->add_option("--video", r.video.path, "write an H.264 mp4 (default DIR/chase.mp4)")
          ->expected(0, 1);
  run->add_option("--size", args->size, "video frame size WxH")->capture_default_str();
  run->add_option("--fps", r.video.fps, "video frames per second")->capture_default_str();
  run->add_option("--speed", r.video.speed, "simulated seconds per video second")
      ->capture_default_str();
  run->add_option("--frames", r.video.frames_dir,
                  "also write every video frame as PNG into this directory");
  run->add_flag("--figures", r.figures, "write the paper's figures (PNG) into DIR/figures");
  run->add_flag("!--no-progress", r.progress, "no progress on stderr");
  run->add_flag("--check", args->check_only,
                "only check the options, the scenario and the input files, then exit (0 = valid)");
  // Internal (standoff batch's first run, its preflight); not in --help.
  run->add_flag("--batch-first-run", r.traffic_start_is_input)->group("");
  run->add_option("--osm-cache", r.osm_cache_dir)->group("");  // internal: standoff batch's cache
  return [args] { return execute(*args); };
}

}  // namespace standoff::app
