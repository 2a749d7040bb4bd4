#pragma once
// The SUMO-backed traffic source, written once for both client libraries. libsumo (embedded) and
// libtraci (a server) expose the same static classes in two namespaces, and their headers cannot
// share a translation unit; each backend's .cpp instantiates this template with its own classes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cosim/traffic_source.h"

namespace standoff::cosim::detail {

// Api supplies: Simulation, Vehicle, Route, Edge, Lane (the static classes of one backend).
template <class Api>
class SumoSource : public TrafficSource {
 public:
  SumoSource(TrafficRequest request, std::string source_name)
      : request_(std::move(request)), source_name_(std::move(source_name)), rng_(request_.seed) {}

  // Called by each backend once its simulation is running (started or connected).
  void start() override {
    connected_ = true;
    target_ = request_.target_id.empty() ? "standoff_target" : request_.target_id;
    if (request_.target_id.empty()) {
      stepUntil(request_.traffic_warmup_s);
      insertRandomTarget();
    } else {
      waitForUserTarget();
    }
    depart_time_ = Api::Simulation::getTime();
    readTruth();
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
      if (request_.target_id.empty() && request_.target_continuous) keepDriving();
    }
    return truth_;
  }

  const TargetTruth& current() const override { return truth_; }
  DriveEnd driveEnd() const override { return end_; }
  std::string sourceName() const override { return source_name_; }
  std::string targetId() const override { return target_; }
  double routeLengthM() const override { return odometer_m_; }
  std::vector<std::string> drivenEdges() const override { return driven_edges_; }
  double targetDepartTime() const override { return depart_time_; }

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
  void stepUntil(double sumo_time) {
    try {
      while (Api::Simulation::getTime() + 1e-9 < sumo_time) Api::Simulation::step();
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  // Non-internal edges whose first lane admits passenger cars.
  std::vector<std::string> passengerEdges() {
    std::vector<std::string> edges;
    for (const std::string& id : Api::Edge::getIDList()) {
      if (id.empty() || id[0] == ':') continue;
      const std::string lane = id + "_0";
      const std::vector<std::string> allowed = Api::Lane::getAllowed(lane);
      const bool ok = allowed.empty() ||
                      std::find(allowed.begin(), allowed.end(), "passenger") != allowed.end();
      if (ok) edges.push_back(id);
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
      const auto stage = Api::Simulation::findRoute(a, b, "DEFAULT_VEHTYPE");
      if (!stage.edges.empty() && stage.length >= min_length) return stage.edges;
    }
    return {};
  }

  void insertRandomTarget() {
    edges_ = passengerEdges();
    if (edges_.empty())
      throw TrafficInputError(networkName() + ": the network has no passenger-car roads");
    const std::vector<std::string> route = randomRoute("", request_.target_min_route_m, 400);
    if (route.empty())
      throw TrafficInputError(networkName() + ": found no drivable passenger route of at least " +
                              std::to_string(static_cast<int>(request_.target_min_route_m)) +
                              " m (traffic.target_min_route_m) in 400 tries");
    addTargetCar(route);
    // The car exists only once SUMO has found room for it on its first lane.
    const double give_up = Api::Simulation::getTime() + 600;
    while (!present()) {
      if (Api::Simulation::getTime() > give_up)
        throw SimulationError("SUMO could not insert the target car within 600 s (blocked lane)");
      stepOnce();
    }
  }

  // The car gets the first free id of standoff_target, standoff_target_2, ...: a server may
  // already know our default id (it replays an earlier run's routes, or another client added it).
  void addTargetCar(const std::vector<std::string>& route) {
    std::string last_error;
    for (int attempt = 1; attempt <= 20; ++attempt) {
      const std::string suffix = attempt == 1 ? "" : "_" + std::to_string(attempt);
      const std::string vehicle = "standoff_target" + suffix;
      const std::string route_id = "standoff_target_route" + suffix;
      try {
        Api::Route::add(route_id, route);
        Api::Vehicle::add(vehicle, route_id, "DEFAULT_VEHTYPE", "now", "best", "base", "max");
        target_ = vehicle;
        return;
      } catch (const std::exception& e) {
        last_error = e.what();
        if (last_error.find("already exists") == std::string::npos) break;
      }
    }
    throw SimulationError("SUMO refused the target car: " + last_error);
  }

  void waitForUserTarget() {
    // A followed vehicle departs when its routes say; wait for it, but not past the end of traffic.
    while (!present()) {
      if (Api::Simulation::getMinExpectedNumber() <= 0 || Api::Simulation::getTime() > 86400)
        throw TrafficInputError("--target " + target_ +
                                ": no such vehicle ever departs in the routes");
      stepOnce();
    }
  }

  void stepOnce() {
    try {
      Api::Simulation::step();
    } catch (const std::exception& e) {
      throw SimulationError(std::string("SUMO failed: ") + e.what());
    }
  }

  bool present() {
    const std::vector<std::string> ids = Api::Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), target_) != ids.end();
  }

  void noteStepEvents() {
    for (const std::string& id : Api::Simulation::getStartingTeleportIDList())
      if (id == target_) end_ = DriveEnd::Teleported;
    for (const std::string& id : Api::Simulation::getArrivedIDList())
      if (id == target_ && end_ == DriveEnd::Running) end_ = DriveEnd::Arrived;
  }

  void readTruth() {
    const auto front = Api::Vehicle::getPosition(target_);
    const double angle_deg = Api::Vehicle::getAngle(target_);
    const double length = Api::Vehicle::getLength(target_);
    // SUMO: compass degrees (0 = north, clockwise) and the front bumper; we: radians from x,
    // centre.
    const double heading = M_PI / 2 - angle_deg * M_PI / 180.0;
    const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
    truth_.t = Api::Simulation::getTime() - depart_time_;
    truth_.heading_rad = std::atan2(dir.y(), dir.x());
    truth_.speed_mps = Api::Vehicle::getSpeed(target_);
    truth_.position = Eigen::Vector2d(front.x, front.y) - 0.5 * length * dir;
    truth_.velocity = truth_.speed_mps * dir;
    truth_.edge = Api::Vehicle::getRoadID(target_);
    odometer_m_ = Api::Vehicle::getDistance(target_);
    if (!truth_.edge.empty() && truth_.edge[0] != ':' &&
        (driven_edges_.empty() || driven_edges_.back() != truth_.edge))
      driven_edges_.push_back(truth_.edge);
  }

  // A car on errands: near the end of its route it is given a new, reachable destination.
  void keepDriving() {
    const std::vector<std::string> route = Api::Vehicle::getRoute(target_);
    const int index = Api::Vehicle::getRouteIndex(target_);
    if (route.empty() || index < static_cast<int>(route.size()) - 2) return;
    const std::vector<std::string> next = randomRoute(route.back(), 500, 100);
    if (next.empty()) return;  // try again next control step
    try {
      Api::Vehicle::changeTarget(target_, next.back());
    } catch (const std::exception&) {
      // No route from where the car is now: it keeps its old destination and we try again later.
    }
  }

  std::string networkName() const {
    return request_.sumocfg_path.empty() ? request_.net_path : request_.sumocfg_path;
  }

  TrafficRequest request_;
  std::string source_name_;
  std::mt19937_64 rng_;
  double step_s_ = request_.step_s;  // SUMO's step length, s
  std::string target_;
  std::vector<std::string> edges_;
  TargetTruth truth_;
  DriveEnd end_ = DriveEnd::Running;
  double depart_time_ = 0;
  double odometer_m_ = 0;
  std::vector<std::string> driven_edges_;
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
