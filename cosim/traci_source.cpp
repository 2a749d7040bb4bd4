// A SUMO server reached through TraCI (libtraci). The server owns the traffic; we may be one of
// several clients, so we take our place in the step order (setOrder).
#include <libsumo/libtraci.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "cosim/sumo_source_impl.h"

namespace standoff::cosim {
namespace {

// libtraci blocks forever on a port that accepts the connection but never answers (not a SUMO
// server, or a stuck one), and offers no timeout. A silent server must not hang the run, so a
// watchdog ends the process with the contract's bad-input status if the handshake takes too long.
class HandshakeWatchdog {
 public:
  HandshakeWatchdog(std::string where, double seconds) : where_(std::move(where)) {
    thread_ = std::thread([this, seconds] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!done_cv_.wait_for(lock, std::chrono::duration<double>(seconds),
                             [this] { return done_; })) {
        std::fprintf(stderr, "standoff: %s: no answer from a SUMO server within %.0f s\n",
                     where_.c_str(), seconds);
        std::fflush(stderr);
        std::_Exit(2);
      }
    });
  }
  ~HandshakeWatchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_all();
    thread_.join();
  }

 private:
  std::string where_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
  std::thread thread_;
};

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Vehicle = libtraci::Vehicle;
  using Route = libtraci::Route;
  using Edge = libtraci::Edge;
  using Lane = libtraci::Lane;
  using VehicleType = libtraci::VehicleType;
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
    {
      const HandshakeWatchdog watchdog(where, 15);
      try {
        // Three attempts a second apart: a closed port fails within seconds, never hangs.
        libtraci::Simulation::init(port_, 3, host_);
      } catch (const std::exception& e) {
        throw TrafficInputError(where + ": cannot connect to a SUMO server (" + e.what() + ")");
      }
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

std::unique_ptr<TrafficSource> makeTraciSource(const TrafficRequest& request,
                                               const std::string& host, int port) {
  return std::make_unique<TraciSource>(request, host, port, 1);
}

}  // namespace standoff::cosim
