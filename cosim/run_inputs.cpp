#include "cosim/run_inputs.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "cosim/route_vehicles.h"
#include "cosim/seeds.h"
#include "cosim/sumo_gui.h"
#include "cosim/sumocfg.h"
#include "cosim/traci_server_check.h"
#include "cosim/traffic_start_check.h"
#include "sumo_net/osm_import.h"
#include "sumo_net/random_trips.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

void checkFileExists(const std::string& path, const std::string& option) {
  // Before anything opens it: a FIFO would block the read forever, a directory "opens" on Linux.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(option + " " + path + ": no such file");
  if (fs::is_directory(status))
    throw InputError(option + " " + path + ": is a directory, not a file");
  if (!fs::is_regular_file(status))
    throw InputError(option + " " + path + ": not a regular file (a FIFO or device?)");
  std::ifstream probe(path);
  if (!probe) throw InputError(option + " " + path + ": cannot read the file");
}

constexpr double kMaxControlSteps = 2e6;

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Background traffic per seed, unless the user's configuration or server brings its own, or the
// trajectory is the only traffic.
bool generatesBackgroundTraffic(const ChaseRequest& r) {
  return r.scenario.traffic.period_s > 0 && r.sumocfg.empty() && r.traci.empty() &&
         r.trajectory.empty();
}

// The background trips depart until the end of the warm-up and the chase, with a minute to spare.
double backgroundTrafficEnd_s(const ChaseRequest& r) {
  return r.scenario.traffic.warmup_s + r.duration_s + 60;
}

// The background trips a run would write: bounded before anything is allocated for them.
void checkBackgroundTripCount(const ChaseRequest& r) {
  const Scenario& s = r.scenario;
  if (!generatesBackgroundTraffic(r)) return;
  const double span_s = backgroundTrafficEnd_s(r);
  if (span_s / s.traffic.period_s > sumo_net::kMaxTrips)
    throw InputError("scenario key 'traffic.period_s' = " + shortNumber(s.traffic.period_s) +
                     " would make more than 1e6 background trips over " + shortNumber(span_s) +
                     " s (traffic.warmup_s + --duration + 60)");
}

// Coordinates this large leave doubles too few digits for ranges, angles and covariances.
void checkNetworkCoordinates(const sumo_net::RoadNetwork& net, const std::string& path) {
  for (double c : net.boundary_m)
    if (!(std::fabs(c) <= 1e7))
      throw InputError(path +
                       ": network coordinates beyond +-1e7 m (convBoundary); "
                       "re-project it to local coordinates (netconvert --offset.x/--offset.y)");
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

// The network as the user gave it: a converted OSM file by its own name, not the cache's.
std::string networkLabel(const ChaseRequest& r, const ResolvedInputs& in) {
  return r.osm.empty() ? in.net_path : "--osm " + r.osm + " (converted)";
}

// A configuration's step length is used when control.Ts is a whole number of them; otherwise the
// run is refused, since replacing the user's step would silently change their traffic.
void applySumocfgTimes(const ChaseRequest& r, const SumoConfigFiles& files, ResolvedInputs& in) {
  const Scenario& s = r.scenario;
  if (files.step_length_s) {
    const double step = *files.step_length_s;
    const double ratio = s.control.Ts / step;
    char text[160];
    if (s.control.sumo_step_s != Scenario{}.control.sumo_step_s &&
        std::fabs(s.control.sumo_step_s - step) > 1e-12) {
      std::snprintf(text, sizeof text,
                    ": its step-length %g s differs from control.sumo_step_s %g s; set one to "
                    "the other",
                    step, s.control.sumo_step_s);
      throw InputError("--sumocfg " + r.sumocfg + text);
    }
    if (ratio < 1 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-6) {
      std::snprintf(text, sizeof text,
                    ": its step-length %g s does not divide control.Ts %g s; make control.Ts a "
                    "whole multiple of it, or change the configuration",
                    step, s.control.Ts);
      throw InputError("--sumocfg " + r.sumocfg + text);
    }
    in.sumo_step_s = step;
  }
  in.sumo_begin_s = files.begin_s.value_or(0);
  if (files.end_s) {
    // The run needs SUMO time up to begin (+ warm-up for a random target) + --duration.
    const double needed =
        in.sumo_begin_s + (r.target.empty() ? s.traffic.warmup_s : 0) + r.duration_s;
    if (*files.end_s < needed) {
      char text[200];
      std::snprintf(text, sizeof text,
                    ": its end %g s comes before the run's end %g s (begin%s + --duration); "
                    "raise <end> or shorten --duration",
                    *files.end_s, needed, r.target.empty() ? " + traffic.warmup_s" : "");
      throw InputError("--sumocfg " + r.sumocfg + text);
    }
  }
}

// --target ID must be declared in the configuration's files; a flow's id means its first vehicle.
void resolveTarget(const ChaseRequest& r, const SumoConfigFiles& files, ResolvedInputs& in) {
  std::vector<std::string> all = files.additionals;
  all.insert(all.end(), files.routes.begin(), files.routes.end());
  std::optional<DeclaredVehicle> found;
  try {
    found = findDeclaredVehicle(all, r.target);
  } catch (const std::exception& e) {
    throw InputError(std::string("--sumocfg ") + e.what());
  }
  if (!found) {
    // F.3 names a flow's vehicle directly.
    const size_t dot = r.target.rfind('.');
    if (dot != std::string::npos && dot > 0) {
      try {
        found = findDeclaredVehicle(all, r.target.substr(0, dot));
      } catch (const std::exception& e) {
        throw InputError(std::string("--sumocfg ") + e.what());
      }
      if (found && found->kind == DeclaredVehicle::Kind::Flow) {
        if (found->depart_s) in.target_depart_s = *found->depart_s;
        return;
      }
      found.reset();
    }
  }
  if (!found)
    throw InputError("--target " + r.target + ": no <vehicle>, <trip> or <flow> with this id in " +
                     r.sumocfg + "'s route or additional files");
  if (found->depart_s) in.target_depart_s = *found->depart_s;
  if (found->kind == DeclaredVehicle::Kind::Flow) {
    in.target_vehicle = firstFlowVehicle(r.target);
    in.target_note = "--target " + r.target + " is a flow (" + found->file +
                     "); following its first vehicle, " + in.target_vehicle;
  }
}

}  // namespace

namespace {

// The options that do not depend on any file: their combinations and bounds.
void checkRequestOptions(const ChaseRequest& r) {
  int traffic_inputs = !r.sumocfg.empty() + !r.osm.empty() + !r.trajectory.empty();
  if (!r.net.empty() && (!r.sumocfg.empty() || !r.osm.empty()))
    throw InputError(
        "--net cannot be combined with --sumocfg or --osm (the network would be ambiguous)");
  if (traffic_inputs > 1) throw InputError("choose one of --sumocfg, --osm and --trajectory");
  if (!r.traci.empty() && !r.trajectory.empty())
    throw InputError("--traci cannot be combined with --trajectory");
  if (r.sumo_gui && (!r.traci.empty() || !r.trajectory.empty()))
    throw InputError(std::string("--sumo-gui cannot be combined with ") +
                     (r.traci.empty() ? "--trajectory (no SUMO runs the car)"
                                      : "--traci (the server shows its own GUI, or none)"));
  if (r.sumo_gui) {
    if (const std::string why = sumoGuiRefusal(); !why.empty())
      throw InputError("--sumo-gui: " + why);
  }
  if (!r.target.empty() && !r.trajectory.empty())
    throw InputError(
        "--target cannot be combined with --trajectory (the trajectory is the target)");
  if (!(r.duration_s > 0) || !(r.duration_s <= kMaxDuration_s))
    throw InputError("--duration must be a positive number of seconds, at most 1e6 (11.6 days)");
  if (!(r.traci_timeout_s >= 0) || !(r.traci_timeout_s <= kMaxTraciTimeout_s))
    throw InputError("--traci-timeout must be a number of seconds in [0, 1e6] (0 = wait forever)");
  checkBackgroundTripCount(r);
  // Each control step writes timeseries rows: bounded like the duration itself (1e6 s at the
  // default Ts = 0.5 s), so a tiny control.Ts cannot make a run of billions of steps.
  if (r.duration_s / r.scenario.control.Ts > kMaxControlSteps)
    throw InputError("--duration " + shortNumber(r.duration_s) + " at control.Ts = " +
                     shortNumber(r.scenario.control.Ts) + " would be more than 2e6 control steps");
  if (r.laws.empty() && r.external_laws.empty())
    throw InputError("--guidance: no guidance law selected");
  for (size_t i = 0; i < r.external_laws.size(); ++i) {
    const std::string& name = r.external_laws[i].name;
    if (const std::string bad = externalLawNameProblem(name); !bad.empty())
      throw InputError("laws: " + bad);
    for (size_t j = 0; j < i; ++j)
      if (r.external_laws[j].name == name) throw InputError("laws: '" + name + "' appears twice");
    if (!r.external_laws[i].make) throw InputError("laws: '" + name + "' has no law to fly");
  }
  if (!r.external_laws.empty() && !r.video.path.empty())
    throw InputError(
        "--video draws the built-in laws only; it cannot be made with laws from "
        "outside the program");
  if (!r.osm_typemaps.empty() && r.osm.empty())
    throw InputError("--osm-typemap needs --osm (it applies to the OpenStreetMap conversion)");
}

}  // namespace

void resolveGeoProjection(ResolvedInputs& in) {
  in.geo.reset();
  if (!in.network) return;
  try {
    in.geo = sumo_net::networkProjection(*in.network);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

ResolvedInputs resolveInputs(const ChaseRequest& r, const std::string& osm_cache_dir) {
  checkRequestOptions(r);
  ResolvedInputs in;
  in.sumo_step_s = r.scenario.control.sumo_step_s;
  in.target_vehicle = r.target;
  if (!r.traci.empty()) parseTraci(r.traci, in);
  if (!r.trajectory.empty()) {
    checkFileExists(r.trajectory, "--trajectory");
    try {
      checkTrajectoryFile(r.trajectory);  // --check refuses a bad trajectory as the run does
    } catch (const TrafficInputError& e) {
      throw InputError(e.what());
    }
    in.net_path = r.net;
  } else if (!r.sumocfg.empty()) {
    checkFileExists(r.sumocfg, "--sumocfg");
    SumoConfigFiles files;
    try {
      files = readSumoConfig(r.sumocfg);
    } catch (const std::exception& e) {
      throw InputError(std::string("--sumocfg ") + e.what());
    }
    in.net_path = files.net;
    in.user_routes = files.routes;
    in.user_additionals = files.additionals;
    applySumocfgTimes(r, files, in);
    if (!r.target.empty() && r.traci.empty()) resolveTarget(r, files, in);
  } else if (!r.osm.empty()) {
    checkFileExists(r.osm, "--osm");
    for (const std::string& typemap : r.osm_typemaps) checkFileExists(typemap, "--osm-typemap");
    const std::string cache =
        osm_cache_dir.empty() ? (fs::path(r.out_dir) / "sumo").string() : osm_cache_dir;
    try {
      in.net_path = sumo_net::convertOsm(r.osm, cache, r.osm_typemaps);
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
    checkNetworkCoordinates(*in.network, in.net_path);
    resolveGeoProjection(in);
    if (r.target.empty() && r.trajectory.empty()) {
      const auto edges = in.network->passengerEdges();
      if (edges.empty())
        throw InputError(networkLabel(r, in) + ": the network has no roads open to passenger cars");
      // A shortest route uses each edge at most once, so a network whose passenger roads
      // (junction-internal ones included) are shorter in total than the minimum route can never
      // give the random target its route.
      double total_m = 0;
      for (const sumo_net::Edge& edge : in.network->edges)
        if (edge.passenger_allowed) total_m += edge.length_m;
      const double min_m = r.scenario.traffic.target_min_route_m;
      if (total_m < min_m)
        throw InputError(networkLabel(r, in) + ": all roads open to passenger cars add up to " +
                         std::to_string(static_cast<long>(total_m)) +
                         " m, less than the random target's minimum route of " +
                         std::to_string(static_cast<long>(min_m)) +
                         " m (lower traffic.target_min_route_m)");
    }
  }
  return in;
}

TrafficRequest makeTrafficRequest(const ChaseRequest& r, const ResolvedInputs& in,
                                  const fs::path& sumo_dir,
                                  std::vector<std::string>& generated_routes) {
  const Scenario& s = r.scenario;
  TrafficRequest t;
  t.net_path = in.net_path;
  t.sumocfg_path = r.sumocfg;
  t.target_id = in.target_vehicle;
  t.target_depart_s = in.target_depart_s;
  t.duration_s = r.duration_s;
  t.seed = r.seed;
  t.step_s = in.sumo_step_s;
  t.traffic_warmup_s = s.traffic.warmup_s;
  t.target_min_route_m = s.traffic.target_min_route_m;
  t.target_continuous = s.traffic.target_continuous;
  t.time_to_teleport_s = s.traffic.time_to_teleport_s;
  t.log_path = (sumo_dir / "sumo.log").string();
  t.answer_timeout_s = r.traci_timeout_s;
  if (generatesBackgroundTraffic(r) && in.network) {
    sumo_net::TripOptions trips;
    trips.begin_s = 0;
    trips.end_s = backgroundTrafficEnd_s(r);
    trips.period_s = s.traffic.period_s;
    const std::string path = (sumo_dir / "background.rou.xml").string();
    sumo_net::writeRandomTrips(*in.network, trips, deriveSeed(r.seed, SeedStream::Route, 7), path);
    t.route_files.push_back(path);
    generated_routes.push_back(path);
  }
  return t;
}

std::unique_ptr<TrafficSource> makeTrafficSource(const ChaseRequest& r, ResolvedInputs& in,
                                                 const fs::path& sumo_dir,
                                                 std::vector<std::string>& generated_routes) {
  if (!r.trajectory.empty()) return makeTrajectorySource(r.trajectory);
  TrafficRequest t = makeTrafficRequest(r, in, sumo_dir, generated_routes);
  if (!r.traci.empty()) {
    // The server's step and network are checked after the handshake, before anything steps.
    t.accept_server = [&r, &in](const ServerFacts& f) { acceptTraciServer(r, f, in); };
    return makeTraciSource(t, in.traci_host, in.traci_port);
  }
  if (r.sumo_gui) return makeSumoGuiSource(t);
  return makeLibsumoSource(t);
}

void checkRunTraffic(const ChaseRequest& r, const ResolvedInputs& in, const fs::path& scratch_dir) {
  if (!r.trajectory.empty() || !r.traci.empty()) return;
  std::vector<std::string> generated_routes;
  TrafficRequest t;
  try {
    t = makeTrafficRequest(r, in, scratch_dir, generated_routes);
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string("--check: ") + e.what());
  }
  try {
    checkTrafficStarts(t);
  } catch (const TrafficInputError& e) {
    throw InputError(e.what());
  }
}

}  // namespace standoff::cosim
