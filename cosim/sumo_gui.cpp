#include "cosim/sumo_gui.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <libsumo/libtraci.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <set>
#include <thread>
#include <vector>

#include "common/subprocess.h"
#include "common/uav_palette.h"
#include "cosim/agent_config.h"
#include "cosim/sumo_source_impl.h"

namespace standoff::cosim {
namespace {

// A loopback port nothing listens on now (sumo-gui binds it a moment later).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw SimulationError("--sumo-gui: cannot open a socket to find a free port");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  int port = -1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  if (port <= 0) throw SimulationError("--sumo-gui: cannot find a free loopback port");
  return port;
}

// The TraCI source of a sumo-gui we started: every question goes to the attached source; the
// process is ended with it.
class SumoGuiSource : public TrafficSource {
 public:
  explicit SumoGuiSource(TrafficRequest request) : request_(std::move(request)) {}
  ~SumoGuiSource() override { close(); }

  void start() override {
    const int port = freePort();
    std::vector<std::string> argv{"sumo-gui"};
    for (const std::string& a : detail::sumoArguments(request_)) argv.push_back(a);
    argv.insert(argv.end(), {"--remote-port", std::to_string(port), "--start", "--quit-on-end",
                             "--delay", "0"});
    common::SubprocessOptions options;
    options.stderr_to = common::OutputTarget::null();
    options.die_with_parent = true;
    try {
      gui_ = common::Subprocess::spawn(argv, options);
    } catch (const common::SubprocessError& e) {
      throw SimulationError(std::string("--sumo-gui: ") + e.what());
    }
    // sumo-gui needs a moment (its window, the network) before it listens.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (true) {
      if (const auto exit = gui_.poll())
        throw SimulationError("--sumo-gui: sumo-gui ended before the chase began (" +
                              exit->describe() + "; its messages are in " + request_.log_path +
                              ")");
      inner_ = makeTraciSource(request_, "127.0.0.1", port);
      try {
        inner_->start();
        return;
      } catch (const TrafficInputError& e) {
        inner_.reset();
        const bool not_yet = std::string(e.what()).find("cannot connect") != std::string::npos;
        if (!not_yet || std::chrono::steady_clock::now() > deadline)
          throw SimulationError(std::string("--sumo-gui: ") + e.what());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }

  const TargetTruth& advance(double dt) override { return inner_->advance(dt); }
  const TargetTruth& current() const override { return inner_->current(); }
  DriveEnd driveEnd() const override { return inner_->driveEnd(); }
  std::string sourceName() const override { return "sumo-gui"; }
  std::string targetId() const override { return inner_->targetId(); }
  double routeLengthM() const override { return inner_->routeLengthM(); }
  std::string targetNote() const override { return inner_->targetNote(); }
  std::vector<std::string> drivenEdges() const override { return inner_->drivenEdges(); }
  std::vector<std::string> targetRoute() const override { return inner_->targetRoute(); }
  double targetDepartTime() const override { return inner_->targetDepartTime(); }
  double targetInsertionTime() const override { return inner_->targetInsertionTime(); }
  double targetSpeedFactor() const override { return inner_->targetSpeedFactor(); }
  std::vector<SignalFacts> signalFacts() const override { return inner_->signalFacts(); }
  const std::vector<NearbyVehicle>& nearbyVehicles() const override {
    return inner_->nearbyVehicles();
  }
  const std::vector<NearbySignal>& nearbySignals() const override {
    return inner_->nearbySignals();
  }

  void close() override {
    if (inner_) inner_->close();  // with --quit-on-end, sumo-gui quits when we leave
    if (gui_.running() && !gui_.poll()) {
      if (!gui_.wait(10).succeeded()) gui_.kill();
    }
  }

 private:
  TrafficRequest request_;
  common::Subprocess gui_;
  std::unique_ptr<TrafficSource> inner_;
};

// The video's colour of the slot (common/uav_palette.h).
libsumo::TraCIColor colourOfSlot(int slot) {
  const common::Rgb c = common::uavRgb(slot);
  return libsumo::TraCIColor(c.r, c.g, c.b, 255);
}

class SumoGuiOverlay : public ChaseObserver {
 public:
  SumoGuiOverlay(double rd_m, std::string target_id)
      : rd_m_(rd_m), target_id_(std::move(target_id)) {}

  void onStep(const ChaseStep& step) override {
    try {
      if (!started_) {
        started_ = true;
        libtraci::GUI::trackVehicle("View #0", target_id_);
        libtraci::GUI::setZoom("View #0", 150);
      }
      for (const LawStep& law : step.laws) {
        const std::string& name = law.team.name();
        for (size_t i = 0; i < law.samples.size(); ++i) {
          const UavSample& uav = law.samples[i];
          place(name + ".uav" + std::to_string(i), uav.position, colourOfSlot(static_cast<int>(i)),
                uav.lost ? "lost uav" : "uav");
        }
        const UavSample& first = law.samples.front();
        if (!first.has_estimate) continue;
        place(name + ".estimate", first.fused_estimate, libsumo::TraCIColor(255, 230, 80, 255),
              "estimate");
        libsumo::TraCIPositionVector circle;
        for (int k = 0; k <= 48; ++k) {
          const double a = 2 * M_PI * k / 48;
          libsumo::TraCIPosition point;
          point.x = first.fused_estimate.x() + rd_m_ * std::cos(a);
          point.y = first.fused_estimate.y() + rd_m_ * std::sin(a);
          circle.value.push_back(point);
        }
        const std::string polygon = name + ".standoff";
        if (shown_.insert(polygon).second)
          libtraci::Polygon::add(polygon, circle, libsumo::TraCIColor(120, 220, 120, 255), false,
                                 "standoff", 20, 3);
        else
          libtraci::Polygon::setShape(polygon, circle);
      }
    } catch (const std::exception& e) {
      throw SimulationError(
          std::string("--sumo-gui: sumo-gui refused the overlay or stopped answering (its window "
                      "closed?): ") +
          e.what());
    }
  }

 private:
  void place(const std::string& id, const Eigen::Vector2d& p, const libsumo::TraCIColor& colour,
             const std::string& type) {
    if (shown_.insert(id).second)
      libtraci::POI::add(id, p.x(), p.y(), colour, type, 30, "", 12, 12);
    else
      libtraci::POI::setPosition(id, p.x(), p.y());
  }

  double rd_m_;
  std::string target_id_;
  bool started_ = false;
  std::set<std::string> shown_;
};

}  // namespace

std::string sumoGuiRefusal() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland))
    return "no display to show sumo-gui on (DISPLAY is not set); on a machine without one, run "
           "standoff under xvfb-run, or leave --sumo-gui out";
  if (common::findOnPath("sumo-gui").empty())
    return "sumo-gui is not on PATH (Debian's sumo package has it)";
  return "";
}

std::unique_ptr<TrafficSource> makeSumoGuiSource(const TrafficRequest& request) {
  return std::make_unique<SumoGuiSource>(request);
}

std::unique_ptr<ChaseObserver> makeSumoGuiOverlay(double rd_m, const std::string& target_id) {
  return std::make_unique<SumoGuiOverlay>(rd_m, target_id);
}

}  // namespace standoff::cosim
