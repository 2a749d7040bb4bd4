// Embedded SUMO (libsumo): one simulation per process.
#include <libsumo/libsumo.h>

#include "cosim/sumo_messages.h"
#include "cosim/sumo_source_impl.h"
#include "cosim/traffic_start_check.h"

namespace standoff::cosim {
namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using Route = libsumo::Route;
  using Edge = libsumo::Edge;
  using Lane = libsumo::Lane;
  using VehicleType = libsumo::VehicleType;
  using TrafficLight = libsumo::TrafficLight;
  using Junction = libsumo::Junction;
};

// Loads the simulation; throws SimulationError("SUMO could not load: <SUMO's reason>").
void startLibsumo(const TrafficRequest& request) {
  std::vector<std::string> cmd{"sumo"};
  for (auto& a : detail::sumoArguments(request)) cmd.push_back(a);
  SumoErrorCapture capture;
  try {
    libsumo::Simulation::start(cmd);
  } catch (const std::exception& e) {
    capture.discard();  // quoted below
    throw SimulationError("SUMO could not load: " + sumoReason(capture.text(), e.what()));
  }
}

// The base class words SUMO's step failures "SUMO failed: <what()>"; libsumo's what() is often a
// bare "Process Error" while the reason went to std::cerr, so the reason replaces it. The base
// class's own findings (a blocked insertion, a refused car) pass unchanged.
[[noreturn]] void rethrowWithReason(const SimulationError& e, SumoErrorCapture& capture) {
  const std::string what = e.what();
  const std::string prefix = "SUMO failed: ";
  if (what.rfind(prefix, 0) != 0) throw e;
  capture.discard();  // quoted below
  throw SimulationError(prefix + sumoReason(capture.text(), what.substr(prefix.size())));
}

class LibsumoSource : public detail::SumoSource<LibsumoApi> {
 public:
  explicit LibsumoSource(const TrafficRequest& request)
      : detail::SumoSource<LibsumoApi>(request, "libsumo") {}

  void start() override {
    startLibsumo(request());
    SumoErrorCapture capture;
    try {
      detail::SumoSource<LibsumoApi>::start();
    } catch (const SimulationError& e) {
      rethrowWithReason(e, capture);
    }
    if (!request().target_id.empty()) refuseUndrivableTargetRoute();
  }

  // Under --ignore-route-errors (which keeps unroutable background trips from aborting the run)
  // SUMO inserts a vehicle whose route has a gap without a word; the car then waits at the gap
  // until it is teleported, and the chase would follow a parked car. Refuse it as bad input.
  void refuseUndrivableTargetRoute() {
    const std::string id = targetId();
    if (libsumo::Vehicle::isRouteValid(id)) return;
    const std::vector<std::string> route = libsumo::Vehicle::getRoute(id);
    std::string gap;
    for (size_t i = 0; i + 1 < route.size() && gap.empty(); ++i) {
      const auto stage = libsumo::Simulation::findRoute(route[i], route[i + 1]);
      if (stage.edges.size() != 2)
        gap = " (no connection between edge '" + route[i] + "' and edge '" + route[i + 1] + "')";
    }
    throw TrafficInputError("--target " + id + ": SUMO finds the vehicle's route not valid" + gap +
                            "; the car could not drive it");
  }

  const TargetTruth& advance(double dt) override {
    SumoErrorCapture capture;
    try {
      return detail::SumoSource<LibsumoApi>::advance(dt);
    } catch (const SimulationError& e) {
      rethrowWithReason(e, capture);
    }
  }
};

}  // namespace

std::unique_ptr<TrafficSource> makeLibsumoSource(const TrafficRequest& request) {
  return std::make_unique<LibsumoSource>(request);
}

void checkTrafficStarts(const TrafficRequest& request) {
  TrafficRequest quiet = request;
  quiet.log_path.clear();  // a check leaves nothing on disk
  LibsumoSource source(quiet);
  try {
    source.start();
  } catch (const SimulationError& e) {
    // The reason the run would give, but as bad input: the user's files are what SUMO refused,
    // and the batch preflight must stop on it.
    throw trafficStartRefusal(e);
  }
  SumoErrorCapture capture;
  capture.discard();  // closing prints nothing useful to a check
  source.close();
}

}  // namespace standoff::cosim
