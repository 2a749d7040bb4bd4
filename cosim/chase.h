#pragma once
// One chase (`standoff run`): a traffic source drives the target, one team of UAV agents per
// guidance law tracks it, and the run's outputs (summary.json, timeseries.csv, scenario.yaml,
// sumo/run.sumocfg, optionally chase.mp4) are written to the output directory.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cosim/errors.h"
#include "cosim/scenario.h"
#include "cosim/uav_agent.h"

namespace standoff::cosim {

struct VideoRequest {
  std::string path;  // empty: no video
  int width = 1280, height = 720;
  double fps = 30;
  double speed = 4;  // simulated seconds per video second
  std::string frames_dir;
  bool whole_network = false;
};

struct ChaseRequest {
  std::string net, sumocfg, osm, trajectory, traci;  // at most one traffic input besides --net
  std::string target;                                // follow this vehicle (else a random car)
  uint64_t seed = 1;
  double duration_s = 600;
  std::vector<Law> laws{Law::Nmpc, Law::Lvfg};
  Scenario scenario;
  std::string out_dir;
  VideoRequest video;
  bool figures = false;
  bool progress = true;  // progress on stderr
  // Told what the user should know about how their inputs were read (e.g. "--target F is a
  // flow; following its first vehicle, F.0"); the library itself never prints.
  std::function<void(const std::string&)> notice;
};

// The bundled default network (found beside the source tree; STANDOFF_DEFAULT_NET overrides).
std::string defaultNetworkPath();

// Runs the chase and writes its outputs; returns the summary. Throws InputError (exit 2) or
// SimulationError (exit 3); on either, no summary.json is left behind.
nlohmann::json runChase(const ChaseRequest& request);

// What runChase checks before it simulates (scenario ranges, the input files, the network), and
// nothing else: no SUMO, no outputs. Throws InputError like runChase. A batch calls it once
// (`standoff run --check`) so that a mistake fails the batch at once, not each of its runs.
void checkChaseRequest(const ChaseRequest& request);

}  // namespace standoff::cosim
