// Embedded SUMO (libsumo): one simulation per process.
#include <libsumo/libsumo.h>

#include "cosim/sumo_source_impl.h"

namespace standoff::cosim {
namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using Route = libsumo::Route;
  using Edge = libsumo::Edge;
  using Lane = libsumo::Lane;
  using VehicleType = libsumo::VehicleType;
};

class LibsumoSource : public detail::SumoSource<LibsumoApi> {
 public:
  explicit LibsumoSource(const TrafficRequest& request)
      : detail::SumoSource<LibsumoApi>(request, "libsumo") {}

  void start() override {
    std::vector<std::string> cmd{"sumo"};
    for (auto& a : detail::sumoArguments(request())) cmd.push_back(a);
    try {
      libsumo::Simulation::start(cmd);
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO could not start: ") + e.what());
    }
    detail::SumoSource<LibsumoApi>::start();
  }
};

}  // namespace

std::unique_ptr<TrafficSource> makeLibsumoSource(const TrafficRequest& request) {
  return std::make_unique<LibsumoSource>(request);
}

}  // namespace standoff::cosim
