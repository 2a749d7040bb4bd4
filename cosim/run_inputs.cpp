#include "cosim/run_inputs.h"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "cosim/seeds.h"
#include "cosim/sumocfg.h"
#include "cosim/traci_server_check.h"
#include "sumo_net/osm_import.h"
#include "sumo_net/random_trips.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

void checkFileExists(const std::string& path, const std::string& option) {
  if (!fs::is_regular_file(path)) throw InputError(option + " " + path + ": no such file");
  std::ifstream probe(path);
  if (!probe) throw InputError(option + " " + path + ": cannot read the file");
}

void parseTraci(const std::string& spec, ResolvedInputs& in) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw InputError("--traci '" + spec + "': expected HOST:PORT");
  in.traci_host = spec.substr(0, colon);
  const std::string port = spec.substr(colon + 1);
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (*end != '\0' || p <= 0 || p > 65535)
    throw InputError("--traci '" + spec + "': port must be a number in 1..65535");
  in.traci_port = static_cast<int>(p);
}

}  // namespace

ResolvedInputs resolveInputs(const ChaseRequest& r) {
  int traffic_inputs = !r.sumocfg.empty() + !r.osm.empty() + !r.trajectory.empty();
  if (!r.net.empty() && (!r.sumocfg.empty() || !r.osm.empty()))
    throw InputError(
        "--net cannot be combined with --sumocfg or --osm (the network would be ambiguous)");
  if (traffic_inputs > 1) throw InputError("choose one of --sumocfg, --osm and --trajectory");
  if (!r.traci.empty() && !r.trajectory.empty())
    throw InputError("--traci cannot be combined with --trajectory");
  if (!r.target.empty() && !r.trajectory.empty())
    throw InputError(
        "--target cannot be combined with --trajectory (the trajectory is the target)");
  if (!(r.duration_s > 0) || !std::isfinite(r.duration_s))
    throw InputError("--duration must be a positive number of seconds");
  if (r.laws.empty()) throw InputError("--guidance: no guidance law selected");

  ResolvedInputs in;
  if (!r.traci.empty()) parseTraci(r.traci, in);
  if (!r.trajectory.empty()) {
    checkFileExists(r.trajectory, "--trajectory");
    in.net_path = r.net;
  } else if (!r.sumocfg.empty()) {
    checkFileExists(r.sumocfg, "--sumocfg");
    try {
      SumoConfigFiles files = readSumoConfig(r.sumocfg);
      in.net_path = files.net;
      in.user_routes = files.routes;
    } catch (const std::exception& e) {
      throw InputError(std::string("--sumocfg ") + e.what());
    }
  } else if (!r.osm.empty()) {
    checkFileExists(r.osm, "--osm");
    try {
      in.net_path = sumo_net::convertOsm(r.osm, (fs::path(r.out_dir) / "sumo").string());
    } catch (const std::exception& e) {
      throw InputError(std::string("--osm ") + e.what());
    }
  } else {
    // A server runs its own network: with --traci and no --net we learn it after connecting,
    // never assume the bundled one.
    in.net_path = !r.net.empty() ? r.net : r.traci.empty() ? defaultNetworkPath() : "";
    if (!r.net.empty()) checkFileExists(r.net, "--net");
  }
  if (!in.net_path.empty()) {
    try {
      in.network = sumo_net::loadRoadNetwork(in.net_path);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    if (r.target.empty() && r.trajectory.empty() && in.network->passengerEdges().empty())
      throw InputError(in.net_path + ": the network has no roads open to passenger cars");
  }
  return in;
}

std::unique_ptr<TrafficSource> makeTrafficSource(const ChaseRequest& r, ResolvedInputs& in,
                                                 const fs::path& sumo_dir,
                                                 std::vector<std::string>& generated_routes) {
  if (!r.trajectory.empty()) return makeTrajectorySource(r.trajectory);
  const Scenario& s = r.scenario;
  TrafficRequest t;
  t.net_path = in.net_path;
  t.sumocfg_path = r.sumocfg;
  t.target_id = r.target;
  t.seed = r.seed;
  t.step_s = s.sumo_step_s;
  t.traffic_warmup_s = s.traffic_warmup_s;
  t.target_min_route_m = s.target_min_route_m;
  t.target_continuous = s.target_continuous;
  t.time_to_teleport_s = s.time_to_teleport_s;
  t.log_path = (sumo_dir / "sumo.log").string();
  // Background traffic per seed, unless the user's configuration or server brings its own.
  if (r.sumocfg.empty() && r.traci.empty() && s.traffic_period_s > 0 && in.network) {
    sumo_net::TripOptions trips;
    trips.begin_s = 0;
    trips.end_s = s.traffic_warmup_s + r.duration_s + 60;
    trips.period_s = s.traffic_period_s;
    const std::string path = (sumo_dir / "background.rou.xml").string();
    sumo_net::writeRandomTrips(*in.network, trips, deriveSeed(r.seed, SeedStream::Route, 7), path);
    t.route_files.push_back(path);
    generated_routes.push_back(path);
  }
  if (!r.traci.empty()) {
    t.accept_server = [&r, &in](const ServerFacts& f) { acceptTraciServer(r, f, in); };
    return makeTraciSource(t, in.traci_host, in.traci_port);
  }
  return makeLibsumoSource(t);
}

}  // namespace standoff::cosim
