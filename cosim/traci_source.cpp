// A SUMO server reached through TraCI (libtraci). The server owns the traffic; we may be one of
// several clients, so we take our place in the step order (setOrder). libtraci talks to the
// server through a TraciRelay, which keeps a hostile or silent peer from aborting or hanging us.
#include <libsumo/libtraci.h>

#include <cstdio>
#include <memory>

#include "cosim/sumo_source_impl.h"
#include "cosim/traci_relay.h"

namespace standoff::cosim {
namespace {

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using Route = libtraci::Route;
  using Edge = libtraci::Edge;
  using Lane = libtraci::Lane;
  using VehicleType = libtraci::VehicleType;
  using TrafficLight = libtraci::TrafficLight;
  using Junction = libtraci::Junction;
};

// The oldest TraCI API level whose commands we use (SUMO 1.0 answers 18; 1.15 answers 20).
constexpr int kOldestApiLevel = 18;

class TraciSource : public detail::SumoSource<LibtraciApi> {
 public:
  TraciSource(const TrafficRequest& request, std::string host, int port, int order)
      : detail::SumoSource<LibtraciApi>(request, "traci"),
        host_(std::move(host)),
        port_(port),
        order_(order),
        where_("--traci " + host_ + ":" + std::to_string(port_)) {}
  ~TraciSource() override { close(); }

  void start() override {
    try {
      connect();
    } catch (...) {
      failed_ = true;
      throw;
    }
  }

  const TargetTruth& advance(double dt) override {
    try {
      return detail::SumoSource<LibtraciApi>::advance(dt);
    } catch (const std::exception& e) {
      failed_ = true;
      throw midRunFailure(e.what());
    }
  }

  void close() override {
    // A peer that is not SUMO may never answer libtraci's close command: end the connection
    // first. A SUMO server gets a proper close, so that it does not fail its other clients.
    if (failed_ && relay_ && (!answered_as_sumo_ || relay_->peerMisbehaved()))
      relay_->disconnect("closed after a failure");
    if (libtraci_open_ && !base_started_) {
      // The handshake failed after libtraci registered its connection: release it.
      try {
        libtraci::Simulation::close();
      } catch (const std::exception&) {
      }
      libtraci_open_ = false;
    }
    detail::SumoSource<LibtraciApi>::close();
    relay_.reset();
  }

 private:
  void connect() {
    try {
      TraciRelayLimits limits;
      limits.answer_timeout_s = request().answer_timeout_s;
      relay_ = std::make_unique<TraciRelay>(host_, port_, limits);
    } catch (const std::exception& e) {
      throw TrafficInputError(where_ + ": cannot connect to a SUMO server (" + e.what() + ")");
    }
    std::pair<int, std::string> version;
    try {
      // libtraci reaches the relay on loopback at once; one attempt is enough.
      libtraci_open_ = true;
      version = libtraci::Simulation::init(relay_->localPort(), 1, "127.0.0.1");
    } catch (const std::exception& e) {
      throw handshakeFailure(e.what(), false);
    }
    if (version.first < kOldestApiLevel || version.second.rfind("SUMO", 0) != 0)
      throw TrafficInputError(
          where_ + ": not a SUMO server (it answered the version request with API level " +
          std::to_string(version.first) + ", '" + version.second + "')");
    answered_as_sumo_ = true;
    const ServerFacts facts = askServer();
    if (request().accept_server) request().accept_server(facts);
    setStepLength(facts.step_s);
    base_started_ = true;  // from here on the base class closes the connection
    try {
      detail::SumoSource<LibtraciApi>::start();
    } catch (const SimulationError& e) {
      throw midRunFailure(e.what());
    } catch (const TrafficInputError&) {
      throw;
    } catch (const std::exception& e) {
      throw midRunFailure(e.what());
    }
  }

  ServerFacts askServer() {
    ServerFacts f;
    f.address = where_;
    try {
      libtraci::Simulation::setOrder(order_);
      f.step_s = libtraci::Simulation::getDeltaT();
      f.net_file = libtraci::Simulation::getOption("net-file");
      const libsumo::TraCIPositionVector b = libtraci::Simulation::getNetBoundary();
      if (b.value.size() == 2)
        f.boundary_m = {b.value[0].x, b.value[0].y, b.value[1].x, b.value[1].y};
      for (const std::string& id : libtraci::Edge::getIDList())
        if (!id.empty() && id[0] != ':') ++f.non_internal_edges;
    } catch (const std::exception& e) {
      throw handshakeFailure(e.what(), true);
    }
    return f;
  }

  // Before the peer has answered like SUMO, a broken exchange means bad input (exit 2).
  TrafficInputError handshakeFailure(const std::string& what, bool version_known) const {
    const std::string reason = relay_->failure();
    if (relay_->peerMisbehaved())
      return TrafficInputError(where_ + ": not a SUMO server (" + reason + ")");
    if (!version_known && reason.empty())
      return TrafficInputError(where_ + ": not a SUMO server (its answer is not TraCI: " + what +
                               ")");
    return TrafficInputError(where_ + ": cannot talk to a SUMO server (" +
                             (reason.empty() ? what : reason) + ")");
  }

  // Once it has, a broken exchange is a SUMO failure (exit 3).
  SimulationError midRunFailure(const std::string& what) const {
    const std::string reason = relay_ ? relay_->failure() : "";
    if (relay_ && relay_->answerTimedOut()) {
      char text[160];
      std::snprintf(text, sizeof text,
                    ": the server sent no answer within %g s (--traci-timeout; 0 waits forever)",
                    request().answer_timeout_s);
      return SimulationError(where_ + text);
    }
    return SimulationError(where_ + ": " + (reason.empty() ? what : reason + " (" + what + ")"));
  }

  std::string host_;
  int port_;
  int order_;
  std::string where_;
  std::unique_ptr<TraciRelay> relay_;
  bool libtraci_open_ = false;
  bool base_started_ = false;
  bool failed_ = false;            // start() or advance() threw
  bool answered_as_sumo_ = false;  // the version answer was SUMO's
};

}  // namespace

std::unique_ptr<TrafficSource> makeTraciSource(const TrafficRequest& request,
                                               const std::string& host, int port) {
  return std::make_unique<TraciSource>(request, host, port, 1);
}

}  // namespace standoff::cosim
