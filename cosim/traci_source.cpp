// A SUMO server reached through TraCI (libtraci). The server owns the traffic; we may be one of
// several clients, so we take our place in the step order (setOrder).
#include <libsumo/libtraci.h>

#include "cosim/sumo_source_impl.h"

namespace standoff::cosim {
namespace {

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using Route = libtraci::Route;
  using Edge = libtraci::Edge;
  using Lane = libtraci::Lane;
};

class TraciSource : public detail::SumoSource<LibtraciApi> {
 public:
  TraciSource(const TrafficRequest& request, std::string host, int port, int order)
      : detail::SumoSource<LibtraciApi>(request, "traci"),
        host_(std::move(host)),
        port_(port),
        order_(order) {}

  void start() override {
    const std::string where = "--traci " + host_ + ":" + std::to_string(port_);
    try {
      // Three attempts a second apart: a closed port fails within seconds, never hangs.
      libtraci::Simulation::init(port_, 3, host_);
    } catch (const std::exception& e) {
      throw TrafficInputError(where + ": cannot connect to a SUMO server (" + e.what() + ")");
    }
    try {
      libtraci::Simulation::setOrder(order_);
    } catch (const std::exception& e) {
      throw SimulationError(where + ": the server refused setOrder: " + e.what());
    }
    detail::SumoSource<LibtraciApi>::start();
  }

 private:
  std::string host_;
  int port_;
  int order_;
};

}  // namespace

std::unique_ptr<TrafficSource> makeTraciSource(const TrafficRequest& request, const std::string& host,
                                               int port) {
  return std::make_unique<TraciSource>(request, host, port, 1);
}

}  // namespace standoff::cosim
