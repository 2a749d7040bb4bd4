#pragma once
// One chase (`standoff run`): a traffic source drives the target, one team of UAV agents per
// guidance law tracks it, and the run's outputs (summary.json, timeseries.csv, scenario.yaml,
// sumo/run.sumocfg, optionally chase.mp4) are written to the output directory.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cosim/chase_loop.h"
#include "cosim/errors.h"
#include "cosim/scenario.h"
#include "cosim/team.h"
#include "cosim/uav_agent.h"
#include "cosim/video_seam.h"

namespace standoff::cosim {

// Longest --duration (11.6 days of simulated time): beyond it the step counters, the background
// trips and the recorded timeseries would grow without a useful bound.
constexpr double kMaxDuration_s = 1e6;
constexpr double kMaxTraciTimeout_s = 1e6;

struct ChaseRequest {
  std::string net, sumocfg, osm, trajectory, traci;  // at most one traffic input besides --net
  std::string target;                                // follow this vehicle (else a random car)
  // Run the traffic in a sumo-gui that the run starts, with the chase drawn into it
  // (cosim/sumo_gui.h); needs a display.
  bool sumo_gui = false;
  // netconvert typemaps read after SUMO's default one when converting --osm
  std::vector<std::string> osm_typemaps;
  uint64_t seed = 1;
  double duration_s = 600;
  std::vector<Law> laws{Law::Nmpc, Law::Lvfg};
  // Laws from outside the registry (the Python API's), flown after `laws` on the same drive.
  std::vector<ExternalLaw> external_laws;
  Scenario scenario;
  std::string out_dir;
  VideoRequest video;
  bool figures = false;
  // SUMO's failures while the traffic starts (load, warm-up, the target's departure) count as
  // bad input (exit 2), as under --check: standoff batch's first run doubles as its preflight.
  bool traffic_start_is_input = false;
  // Where an --osm conversion is cached (empty: DIR/sumo); standoff batch shares one cache among
  // its runs, so the network is converted once.
  std::string osm_cache_dir;
  // Draws the video and the figures (the app plugs in render/); needed only when they are asked
  // for.
  Renderer renderer;
  bool progress = true;  // progress on stderr
  // With --traci: how long the server may leave one request unanswered after the handshake
  // before the run fails (exit 3); 0 waits forever. At most kMaxTraciTimeout_s.
  double traci_timeout_s = 60;
  // Told what the user should know about how their inputs were read (e.g. "--target F is a
  // flow; following its first vehicle, F.0"); the library itself never prints.
  std::function<void(const std::string&)> notice;
  // Polled once per control step; true ends the run with Interrupted. Null: the SIGINT/SIGTERM
  // flag of cosim/interrupt.h.
  std::function<bool()> interrupted;
};

// The bundled default network: share/standoff/urban.net.xml.gz beside the binary's folder
// (common/resources.h); STANDOFF_DEFAULT_NET overrides. Throws InputError when it is missing.
std::string defaultNetworkPath();

// Runs the chase and writes its outputs; returns the summary. Throws InputError (exit 2) or
// SimulationError (exit 3); on either, no summary.json is left behind.
nlohmann::json runChase(const ChaseRequest& request);

// runChase in three parts, for a caller that steps the loop itself (the Python environment,
// python/): the constructor does everything before the first control step (it validates, starts
// the traffic, makes the teams and opens the outputs in the staging folder), loop() is the one
// control loop, which the caller runs to its end, and finish() writes and publishes the outputs
// and returns the summary. Destroyed without finish() (an error, an abandoned environment), the
// session leaves DIR as it was. The request must outlive the session.
class ChaseSession {
 public:
  explicit ChaseSession(const ChaseRequest& request);
  ~ChaseSession();
  ChaseSession(const ChaseSession&) = delete;
  ChaseSession& operator=(const ChaseSession&) = delete;

  ChaseLoop& loop();
  const std::vector<Team>& teams() const;
  // Once loop().finishStep() has returned false.
  nlohmann::json finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// What runChase checks before it simulates (scenario ranges, the input files, the network), and
// whether the traffic starts (embedded SUMO loads the inputs, warms up and lets the target
// depart, then closes); no outputs: an --osm file is converted, and trips are written, in a
// temporary directory that is removed. Throws InputError like runChase, also for what SUMO
// refuses (the run reports that as SimulationError, exit 3). A batch calls it once
// (`standoff run --check`) so that a mistake fails the batch at once, not each of its runs.
void checkChaseRequest(const ChaseRequest& request);

}  // namespace standoff::cosim
