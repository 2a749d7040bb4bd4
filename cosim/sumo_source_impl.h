#pragma once
// The SUMO-backed traffic source, written once for both client libraries. libsumo (embedded) and
// libtraci (a server) expose the same static classes in two namespaces, and their headers cannot
// share a translation unit; each backend's .cpp instantiates this template with its own classes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

// The data types and protocol constants both backends share (namespace libsumo in both).
#include <libsumo/TraCIConstants.h>
#include <libsumo/TraCIDefs.h>

#include "cosim/traffic_source.h"

namespace standoff::cosim::detail {

// A vehicle as SUMO gives it (its front bumper, compass degrees: 0 = north, clockwise) and as
// standoff has it (its centre, radians from the x axis, counter-clockwise).
struct VehiclePose {
  Eigen::Vector2d centre;
  Eigen::Vector2d direction;  // unit vector of the heading
  double heading_rad;         // in (-pi, pi]
};

inline VehiclePose centrePose(double front_x, double front_y, double angle_deg, double length_m) {
  const double heading = M_PI / 2 - angle_deg * M_PI / 180.0;
  const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  return {Eigen::Vector2d(front_x, front_y) - 0.5 * length_m * dir, dir,
          std::atan2(dir.y(), dir.x())};
}

// Api supplies: Simulation, Vehicle, Route, Edge, Lane, VehicleType, TrafficLight, Junction (the
// static classes of one backend).
template <class Api>
class SumoSource : public TrafficSource {
 public:
  SumoSource(TrafficRequest request, std::string source_name)
      : request_(std::move(request)), source_name_(std::move(source_name)), rng_(request_.seed) {}

  // Called by each backend once its simulation is running (started or connected).
  void start() override {
    connected_ = true;
    target_ = request_.target_id.empty() ? "standoff_target" : request_.target_id;
    // The warm-up counts from where the traffic starts: a configuration's <begin>, or a server's
    // current time.
    const double begin = Api::Simulation::getTime();
    if (request_.target_id.empty()) {
      stepUntil(begin + request_.traffic_warmup_s);
      insertRandomTarget();
    } else {
      waitForUserTarget(begin);
    }
    depart_time_ = Api::Simulation::getTime();
    try {
      speed_factor_ = Api::Vehicle::getSpeedFactor(target_);
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
    readTruth();
    readSignals();
    watchNearby();
  }

  const TargetTruth& advance(double dt) override {
    const int steps = static_cast<int>(std::lround(dt / step_s_));
    for (int i = 0; i < steps && end_ == DriveEnd::Running; ++i) {
      try {
        Api::Simulation::step();
        noteStepEvents();
      } catch (const std::exception& e) {
        throw SimulationError(std::string("SUMO failed: ") + e.what());
      }
    }
    if (end_ == DriveEnd::Running) {
      readTruth();
      readNearby();
      readNearbySignals();
      if (request_.target_id.empty() && request_.target_continuous) keepDriving();
    }
    return truth_;
  }

  const TargetTruth& current() const override { return truth_; }
  DriveEnd driveEnd() const override { return end_; }
  std::string sourceName() const override { return source_name_; }
  std::string targetId() const override { return target_; }
  std::string targetNote() const override { return note_; }
  double routeLengthM() const override { return odometer_m_; }
  std::vector<std::string> drivenEdges() const override { return driven_edges_; }
  std::vector<std::string> targetRoute() const override { return planned_route_; }
  double targetDepartTime() const override { return depart_time_; }
  double targetInsertionTime() const override { return insertion_time_; }
  double targetSpeedFactor() const override { return speed_factor_; }
  std::vector<SignalFacts> signalFacts() const override { return signals_; }
  const std::vector<NearbyVehicle>& nearbyVehicles() const override { return nearby_; }
  const std::vector<NearbySignal>& nearbySignals() const override { return nearby_signals_; }

  void close() override {
    if (closed_) return;
    closed_ = true;
    // libtraci dereferences a null connection when closing one that never opened.
    if (!connected_) return;
    try {
      Api::Simulation::close();
    } catch (const std::exception&) {
      // Closing a simulation that already failed must not mask the original error.
    }
  }
  ~SumoSource() override { close(); }

 protected:
  const TrafficRequest& request() const { return request_; }
  // A server runs at its own step length, not the one we asked for (request.step_s).
  void setStepLength(double step_s) { step_s_ = step_s; }

 private:
  // SUMO's context subscription reports the vehicles around the target after every step, in
  // one answer (a TraCI server: one round trip, not one per vehicle).
  // The lights are placed once, at the mean of the junctions they control.
  void watchNearby() {
    try {
      if (request_.nearby_radius_m > 0)
        Api::Vehicle::subscribeContext(
            target_, libsumo::CMD_GET_VEHICLE_VARIABLE, request_.nearby_radius_m,
            {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_LENGTH});
      if (!(request_.nearby_signal_radius_m > 0)) return;
      for (const std::string& id : Api::TrafficLight::getIDList()) {
        Eigen::Vector2d sum(0, 0);
        int n = 0;
        for (const std::string& junction : Api::TrafficLight::getControlledJunctions(id)) {
          const auto p = Api::Junction::getPosition(junction);
          sum += Eigen::Vector2d(p.x, p.y);
          ++n;
        }
        if (n > 0) lights_.push_back({id, sum / n});
      }
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  void readNearbySignals() {
    nearby_signals_.clear();
    const double r2 = request_.nearby_signal_radius_m * request_.nearby_signal_radius_m;
    try {
      for (const auto& [id, centre] : lights_)
        if ((centre - truth_.position).squaredNorm() <= r2)
          nearby_signals_.push_back({id, Api::TrafficLight::getRedYellowGreenState(id)});
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  void readNearby() {
    nearby_.clear();
    if (!(request_.nearby_radius_m > 0)) return;
    libsumo::SubscriptionResults around;
    try {
      around = Api::Vehicle::getContextSubscriptionResults(target_);
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
    for (const auto& [id, values] : around) {
      if (id == target_) continue;
      const auto position = values.find(libsumo::VAR_POSITION);
      const auto angle = values.find(libsumo::VAR_ANGLE);
      const auto length = values.find(libsumo::VAR_LENGTH);
      if (position == values.end() || angle == values.end() || length == values.end()) continue;
      const auto* front = dynamic_cast<const libsumo::TraCIPosition*>(position->second.get());
      const auto* angle_deg = dynamic_cast<const libsumo::TraCIDouble*>(angle->second.get());
      const auto* length_m = dynamic_cast<const libsumo::TraCIDouble*>(length->second.get());
      if (!front || !angle_deg || !length_m) continue;
      const VehiclePose pose = centrePose(front->x, front->y, angle_deg->value, length_m->value);
      nearby_.push_back({id, pose.centre, pose.heading_rad, length_m->value});
    }
  }

  // What the lights' programs say at the chase's start (TrafficSource::signalFacts).
  void readSignals() {
    try {
      const double now = Api::Simulation::getTime();
      for (const std::string& id : Api::TrafficLight::getIDList()) {
        const std::string program = Api::TrafficLight::getProgram(id);
        for (const auto& logic : Api::TrafficLight::getAllProgramLogics(id)) {
          if (logic.programID != program) continue;
          SignalFacts facts;
          if (fixedTimeFacts(id, logic, now, facts)) signals_.push_back(std::move(facts));
        }
      }
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed reading its traffic lights: ") + e.what());
    }
  }

  template <class Logic>
  static bool fixedTimeFacts(const std::string& id, const Logic& logic, double now,
                             SignalFacts& facts) {
    constexpr int kStatic = 0;  // libsumo::TRAFFICLIGHT_TYPE_STATIC
    if (logic.type != kStatic || logic.phases.empty()) return false;
    facts.id = id;
    for (const auto& phase : logic.phases) {
      if (!phase || !phase->next.empty() || !(phase->duration > 0)) return false;
      facts.phases.push_back({phase->duration, phase->state});
    }
    facts.phase = Api::TrafficLight::getPhase(id);
    facts.remaining_s = Api::TrafficLight::getNextSwitch(id) - now;
    if (facts.phase < 0 || facts.phase >= static_cast<int>(facts.phases.size())) return false;
    const auto links = Api::TrafficLight::getControlledLinks(id);
    for (std::size_t i = 0; i < links.size(); ++i)
      for (const auto& link : links[i])
        facts.links.push_back({static_cast<int>(i), link.fromLane, link.viaLane, link.toLane});
    return true;
  }

  void stepUntil(double sumo_time) {
    try {
      while (Api::Simulation::getTime() + 1e-9 < sumo_time) Api::Simulation::step();
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  // Non-internal edges with a lane that admits passenger cars: the same rule as
  // sumo_net::Edge::passenger_allowed. Lane 0 alone would not do: SUMO's imports with sidewalks
  // or bus lanes make lane 0 a sidewalk or a bus lane, and most of a city would not count.
  std::vector<std::string> passengerEdges() {
    std::vector<std::string> edges;
    for (const std::string& id : Api::Edge::getIDList()) {
      if (id.empty() || id[0] == ':') continue;
      const int lanes = Api::Edge::getLaneNumber(id);
      for (int i = 0; i < lanes; ++i) {
        const std::vector<std::string> allowed =
            Api::Lane::getAllowed(id + "_" + std::to_string(i));
        if (allowed.empty() ||
            std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end()) {
          edges.push_back(id);
          break;
        }
      }
    }
    std::sort(edges.begin(), edges.end());  // a stable order, so the seed alone picks the route
    return edges;
  }

  // A checked random route from `from` (or a random edge) at least min_length long; empty if none.
  std::vector<std::string> randomRoute(const std::string& from, double min_length, int tries) {
    if (edges_.empty()) return {};
    std::uniform_int_distribution<size_t> pick(0, edges_.size() - 1);
    for (int i = 0; i < tries; ++i) {
      const std::string a = from.empty() ? edges_[pick(rng_)] : from;
      const std::string b = edges_[pick(rng_)];
      if (a == b) continue;
      // SUMO builds a temporary vehicle of this type for findRoute: with the default type it
      // would draw a speed factor from the random stream of a's first lane, and a replay, which
      // does not look for routes, would see that stream shifted.
      const auto stage = Api::Simulation::findRoute(a, b, kTargetVehicleType);
      if (!stage.edges.empty() && stage.length >= min_length) return stage.edges;
    }
    return {};
  }

  void insertRandomTarget() {
    defineTargetType();
    edges_ = passengerEdges();
    if (edges_.empty())
      throw TrafficInputError(networkName() + ": the network has no passenger-car roads");
    std::vector<std::string> route = randomRoute("", request_.target_min_route_m, 400);
    if (!route.empty()) route = extendedRoute(route);
    if (route.empty())
      throw TrafficInputError(networkName() + ": found no drivable passenger route of at least " +
                              std::to_string(static_cast<int>(request_.target_min_route_m)) +
                              " m (traffic.target_min_route_m) in 400 tries");
    addTargetCar(route);
    planned_route_ = route;
    // The car exists only once SUMO has found room for it on its first lane.
    const double give_up = Api::Simulation::getTime() + 600;
    while (true) {
      const double before = Api::Simulation::getTime();
      if (before > give_up)
        throw SimulationError("SUMO could not insert the target car within 600 s (blocked lane)");
      stepOnce();
      // SUMO's depart time is the time of the step that inserted it.
      if (present()) {
        insertion_time_ = before;
        break;
      }
    }
  }

  // The car gets the first free id of standoff_target, standoff_target_2, ...: a server may
  // already know our default id (it replays an earlier run's routes, or another client added it).
  void addTargetCar(const std::vector<std::string>& route) {
    const double speed_factor = drawSpeedFactor();
    std::string last_error;
    for (int attempt = 1; attempt <= 20; ++attempt) {
      const std::string suffix = attempt == 1 ? "" : "_" + std::to_string(attempt);
      const std::string vehicle = "standoff_target" + suffix;
      const std::string route_id = "standoff_target_route" + suffix;
      try {
        Api::Route::add(route_id, route);
        Api::Vehicle::add(vehicle, route_id, kTargetVehicleType, "now", "best", "base", "max");
        Api::Vehicle::setSpeedFactor(vehicle, speed_factor);
        target_ = vehicle;
        return;
      } catch (const std::exception& e) {
        last_error = e.what();
        if (last_error.find("already exists") == std::string::npos) break;
      }
    }
    throw SimulationError("SUMO refused the target car: " + last_error);
  }

  // kTargetVehicleType (see traffic_source.h); a server may know it already from an earlier run.
  void defineTargetType() {
    try {
      const std::vector<std::string> types = Api::VehicleType::getIDList();
      if (std::find(types.begin(), types.end(), kTargetVehicleType) == types.end())
        Api::VehicleType::copy("DEFAULT_VEHTYPE", kTargetVehicleType);
      Api::VehicleType::setSpeedDeviation(kTargetVehicleType, 0);
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO refused the target's vehicle type: ") + e.what());
    }
  }

  // SUMO's default speed factor distribution for cars, normc(1, 0.1, 0.2, 2), from the run's seed.
  double drawSpeedFactor() {
    std::normal_distribution<double> normal(1.0, 0.1);
    for (int i = 0; i < 100; ++i) {
      const double f = normal(rng_);
      // Four decimals, so that the replay's route file carries exactly this number.
      if (f >= 0.2 && f <= 2) return std::round(f * 1e4) / 1e4;
    }
    return 1.0;
  }

  void waitForUserTarget(double begin) {
    // A followed vehicle departs when its routes say; wait for it, but not past the end of the
    // traffic, nor longer than a run's duration past its declared departure (or the start, when
    // the departure is unknown): a flow runs all day, and a blocked vehicle may never get in.
    const double limit = std::max(begin, request_.target_depart_s) + request_.duration_s;
    const std::string first_of_flow = target_ + ".0";
    while (true) {
      const double before = Api::Simulation::getTime();
      if (present()) break;
      // Unread routes (a server's): a flow's id is known only by its vehicles, F.0 first.
      if (request_.target_depart_s < 0 && isRunning(first_of_flow)) {
        note_ = "--target " + target_ + " is a flow; following its first vehicle, " + first_of_flow;
        target_ = first_of_flow;
        break;
      }
      if (Api::Simulation::getMinExpectedNumber() <= 0)
        throw TrafficInputError("--target " + target_ + ": no such vehicle ever departs (SUMO's " +
                                "traffic ended at " + seconds(before) + " without it)");
      if (before > limit)
        throw TrafficInputError(
            "--target " + target_ + ": the vehicle had not departed by " + seconds(limit) +
            (request_.target_depart_s >= 0 ? " (its declared departure + --duration)"
                                           : " (the start + --duration)"));
      stepOnce();
      insertion_time_ = before;
    }
  }

  static std::string seconds(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", t);
    return text;
  }

  void stepOnce() {
    try {
      Api::Simulation::step();
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  bool present() { return isRunning(target_); }

  bool isRunning(const std::string& id) {
    const std::vector<std::string> ids = Api::Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  }

  void noteStepEvents() {
    for (const std::string& id : Api::Simulation::getStartingTeleportIDList())
      if (id == target_) end_ = DriveEnd::Teleported;
    for (const std::string& id : Api::Simulation::getArrivedIDList())
      if (id == target_ && end_ == DriveEnd::Running) end_ = DriveEnd::Arrived;
  }

  void readTruth() {
    const auto front = Api::Vehicle::getPosition(target_);
    const double length = Api::Vehicle::getLength(target_);
    const VehiclePose pose = centrePose(front.x, front.y, Api::Vehicle::getAngle(target_), length);
    truth_.t = Api::Simulation::getTime() - depart_time_;
    truth_.heading_rad = pose.heading_rad;
    truth_.speed_mps = Api::Vehicle::getSpeed(target_);
    truth_.position = pose.centre;
    truth_.length_m = length;
    truth_.velocity = truth_.speed_mps * pose.direction;
    truth_.edge = Api::Vehicle::getRoadID(target_);
    odometer_m_ = Api::Vehicle::getDistance(target_);
    if (!truth_.edge.empty() && truth_.edge[0] != ':' &&
        (driven_edges_.empty() || driven_edges_.back() != truth_.edge))
      driven_edges_.push_back(truth_.edge);
  }

  // A car on errands: its route is extended, leg by leg, so that it always reaches further ahead
  // than SUMO looks when it chooses lanes (at least 4 edges and 3000 m past the current edge,
  // MSVehicle::updateBestLanes). The edges ahead never change, only grow; so the car drives as it
  // would on the whole route it ends up driving, which is what the replay's route file gives it.
  void keepDriving() {
    const std::vector<std::string> route = Api::Vehicle::getRoute(target_);
    const int index = Api::Vehicle::getRouteIndex(target_);
    if (route.empty() || index < 0 || index >= static_cast<int>(route.size())) return;
    const std::vector<std::string> ahead(route.begin() + index, route.end());
    if (reachesFarEnough(ahead)) return;
    const std::vector<std::string> longer = extendedRoute(ahead);
    if (longer.size() == ahead.size()) return;  // no leg found: try again next control step
    try {
      Api::Vehicle::setRoute(target_, longer);
      planned_route_.insert(planned_route_.end(), longer.begin() + ahead.size(), longer.end());
    } catch (const std::exception&) {
      // SUMO refused the extension (e.g. mid-junction): try again next control step.
    }
  }

  bool reachesFarEnough(const std::vector<std::string>& route) {
    constexpr size_t kEdgesAhead = 8;      // SUMO looks at least 4 past the current edge
    constexpr double kMetresAhead = 4000;  // and at least 3000 m
    double length = 0;
    for (size_t i = 1; i < route.size(); ++i) length += edgeLength(route[i]);
    return route.size() > kEdgesAhead && length >= kMetresAhead;
  }

  // `route` followed by random legs until it reaches far enough (or no leg is found).
  std::vector<std::string> extendedRoute(std::vector<std::string> route) {
    for (int leg = 0; leg < 20 && !reachesFarEnough(route); ++leg) {
      const std::vector<std::string> next = randomRoute(route.back(), 500, 100);
      if (next.size() < 2) break;
      route.insert(route.end(), next.begin() + 1, next.end());
    }
    return route;
  }

  double edgeLength(const std::string& edge) {
    const auto known = edge_length_m_.find(edge);
    if (known != edge_length_m_.end()) return known->second;
    const double length = Api::Lane::getLength(edge + "_0");
    edge_length_m_.emplace(edge, length);
    return length;
  }

  std::string networkName() const {
    return request_.sumocfg_path.empty() ? request_.net_path : request_.sumocfg_path;
  }

  TrafficRequest request_;
  std::string source_name_;
  std::mt19937_64 rng_;
  double step_s_ = request_.step_s;  // SUMO's step length, s
  std::string target_;
  std::string note_;
  std::vector<std::string> edges_;
  std::map<std::string, double> edge_length_m_;
  TargetTruth truth_;
  DriveEnd end_ = DriveEnd::Running;
  double depart_time_ = 0;
  double insertion_time_ = 0;
  std::vector<SignalFacts> signals_;
  std::vector<NearbyVehicle> nearby_;
  std::vector<std::pair<std::string, Eigen::Vector2d>> lights_;  // id, where
  std::vector<NearbySignal> nearby_signals_;
  double speed_factor_ = std::nan("");
  double odometer_m_ = 0;
  std::vector<std::string> driven_edges_;
  std::vector<std::string> planned_route_;  // a random target's whole route, as SUMO has it
  bool closed_ = false;
  bool connected_ = false;
};

// The SUMO command line shared by both backends.
inline std::vector<std::string> sumoArguments(const TrafficRequest& r) {
  std::vector<std::string> args;
  if (!r.sumocfg_path.empty()) {
    args = {"-c", r.sumocfg_path};
  } else {
    args = {"-n", r.net_path};
  }
  if (!r.route_files.empty()) {
    std::string joined;
    for (const auto& f : r.route_files) joined += (joined.empty() ? "" : ",") + f;
    // With a sumocfg, these add to its own routes.
    args.insert(args.end(), {r.sumocfg_path.empty() ? "-r" : "--additional-files", joined});
  }
  char step[32];
  std::snprintf(step, sizeof step, "%.6g", r.step_s);
  args.insert(
      args.end(),
      {"--step-length", step, "--seed", std::to_string(r.seed % 2147483647), "--time-to-teleport",
       std::to_string(static_cast<int>(r.time_to_teleport_s)), "--ignore-route-errors", "true",
       "--no-step-log", "true", "--duration-log.disable", "true", "--no-warnings", "true"});
  if (!r.log_path.empty()) args.insert(args.end(), {"--log", r.log_path});
  return args;
}

}  // namespace standoff::cosim::detail
