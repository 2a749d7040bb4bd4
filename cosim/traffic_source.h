#pragma once
// Where the target's truth comes from: embedded libsumo, a SUMO server through TraCI, or a
// recorded trajectory. The rest of the co-simulator sees only this interface, so SUMO's
// conventions (front-bumper position, compass angle in degrees) are converted once, here.
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace standoff::cosim {

// The target's truth at one instant, in SUMO network coordinates.
struct TargetTruth {
  double t = 0;                    // seconds since the chase began
  Eigen::Vector2d position{0, 0};  // CENTRE of the car, m
  Eigen::Vector2d velocity{0, 0};  // m/s
  double heading_rad = 0;          // from the x axis, counter-clockwise
  double speed_mps = 0;
  double length_m = 0;  // the car's length (0 when unknown: a trajectory replay)
  std::string edge;     // current edge ("" when unknown)
};

// Another vehicle near the target, as the record and the video have it.
struct NearbyVehicle {
  std::string id;
  Eigen::Vector2d position{0, 0};  // CENTRE, m
  double heading_rad = 0;          // from the x axis, counter-clockwise
  double length_m = 5;
};

// A traffic light near the target and what it shows (SUMO's state string, a character per link).
struct NearbySignal {
  std::string tls;
  std::string state;
};

enum class DriveEnd { Running, Arrived, Teleported };

// A traffic light whose program runs on fixed times, as SUMO ran it when the chase began.
struct SignalFacts {
  struct Phase {
    double duration_s = 0;
    std::string state;  // one signal character per link index
  };
  struct Link {
    int index = 0;                             // into each phase's state
    std::string from_lane, via_lane, to_lane;  // via_lane empty without internal lanes
  };
  std::string id;
  std::vector<Phase> phases;
  int phase = 0;           // shown at chase time 0
  double remaining_s = 0;  // until it switches
  std::vector<Link> links;
};

// What a SUMO server says about itself once we are connected (a TraCI source only).
struct ServerFacts {
  std::string address;   // "--traci HOST:PORT", for messages
  double step_s = 0;     // the server's step length (Simulation::getDeltaT)
  std::string net_file;  // its net-file option as the server was given it (may be relative)
  std::array<double, 4> boundary_m{0, 0, 0, 0};  // its network's convBoundary
  int non_internal_edges = 0;
};

// What a run's traffic needs to start.
struct TrafficRequest {
  std::string net_path;                  // .net.xml(.gz); may be empty with a sumocfg
  std::string sumocfg_path;              // user's SUMO configuration, or empty
  std::vector<std::string> route_files;  // background traffic generated for this run
  std::string target_id;                 // follow this vehicle; empty = a new car on a random route
  double target_depart_s = -1;           // its declared departure (SUMO time), -1 if unknown
  double duration_s = 600;               // the run's --duration: bounds the wait for target_id
  uint64_t seed = 1;
  double step_s = 0.1;
  double traffic_warmup_s = 120;  // SUMO time before a random target departs
  double target_min_route_m = 2000;
  bool target_continuous = true;
  double time_to_teleport_s = 300;
  std::string log_path;          // SUMO's message log
  double answer_timeout_s = 60;  // a TraCI server's longest silence after the handshake; 0 = none
  // The other vehicles and the traffic lights within these distances of the target are
  // reported (nearbyVehicles, nearbySignals) for the record and the video; 0 = none.
  double nearby_radius_m = 300;
  double nearby_signal_radius_m = 700;  // the lights: as far as the video shows around the car
  // A TraCI source calls this after the handshake and before it touches the simulation; it throws
  // (InputError or TrafficInputError) to refuse a server whose step or network does not fit.
  std::function<void(const ServerFacts&)> accept_server;
};

// The vehicle type of the random target: SUMO's default car, but with speedDev 0, so that SUMO
// draws no speed factor for it (standoff draws one from the run's seed and sets it). A draw would
// come from the random stream of its first lane at the moment the car is built, which differs
// between a run (built when inserted by TraCI) and its replay (built when its route file is
// read), and shift that stream for every vehicle after it: the replay's traffic would differ.
inline constexpr const char* kTargetVehicleType = "standoff_target_type";

// Raised for SUMO failures (exit 3) as opposed to bad input (exit 2).
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Raised for bad input found while starting the traffic (exit 2).
struct TrafficInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TrafficSource {
 public:
  virtual ~TrafficSource() = default;
  // Brings the target into the simulation; afterwards current() is its first truth (t = 0).
  virtual void start() = 0;
  // Advances by dt seconds (a whole number of SUMO steps) and returns the new truth.
  virtual const TargetTruth& advance(double dt) = 0;
  virtual const TargetTruth& current() const = 0;
  virtual DriveEnd driveEnd() const = 0;
  // Everything the summary wants to know about the drive so far.
  virtual std::string sourceName() const = 0;  // libsumo | traci | trajectory
  virtual std::string targetId() const = 0;
  virtual double routeLengthM() const = 0;  // distance driven, m
  // What the user should be told about the target once started (e.g. a flow's id followed as
  // its first vehicle), "" if nothing; the caller decides how to say it.
  virtual std::string targetNote() const { return ""; }
  // The edges the target drove, in order (for the replayable route file); empty if unknown.
  virtual std::vector<std::string> drivenEdges() const { return {}; }
  // The random target's whole route as SUMO knew it at the end: the edges driven and those still
  // ahead (so that a replay's car sees the same road ahead up to the end); empty if unknown.
  virtual std::vector<std::string> targetRoute() const { return {}; }
  virtual double targetDepartTime() const { return 0; }  // SUMO time the chase began
  // How the target entered SUMO, so that a replay can insert it identically: the step in which
  // it departed (SUMO's depart time), and the speed factor SUMO drew for it. NaN if unknown.
  virtual double targetInsertionTime() const { return targetDepartTime(); }
  virtual double targetSpeedFactor() const { return std::nan(""); }
  // The fixed-time traffic lights as they stood when the chase began (after start()); lights
  // whose phases depend on the traffic (actuated, delay-based) or jump (a phase's "next") are
  // left out. Empty without SUMO.
  virtual std::vector<SignalFacts> signalFacts() const { return {}; }
  // The other vehicles within TrafficRequest::nearby_radius_m of the target at the current
  // truth; empty without SUMO and at the first truth (SUMO reports them after a step).
  virtual const std::vector<NearbyVehicle>& nearbyVehicles() const {
    static const std::vector<NearbyVehicle> none;
    return none;
  }
  // The traffic lights whose junctions lie within TrafficRequest::nearby_signal_radius_m of
  // the target, and their states at the current truth.
  virtual const std::vector<NearbySignal>& nearbySignals() const {
    static const std::vector<NearbySignal> none;
    return none;
  }
  virtual void close() {}
};

std::unique_ptr<TrafficSource> makeLibsumoSource(const TrafficRequest& request);
std::unique_ptr<TrafficSource> makeTraciSource(const TrafficRequest& request,
                                               const std::string& host, int port);
std::unique_ptr<TrafficSource> makeTrajectorySource(const std::string& csv_path);
// Reads and checks a trajectory CSV as makeTrajectorySource does (throws TrafficInputError), so
// that `standoff run --check` refuses what the run would.
void checkTrajectoryFile(const std::string& csv_path);

}  // namespace standoff::cosim
