#pragma once
// A run's inputs resolved before anything is simulated: which network, which traffic, which
// target, and the traffic source built from them.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/chase.h"
#include "cosim/traffic_source.h"
#include "sumo_net/geo_projection.h"
#include "sumo_net/road_network.h"

namespace standoff::cosim {

// The inputs of a run, resolved: which network, which traffic, which target.
struct ResolvedInputs {
  std::string net_path;                       // may be empty (trajectory replay without --net)
  std::vector<std::string> user_routes;       // the user's .sumocfg route-files
  std::vector<std::string> user_additionals;  // and its additional-files (vTypes, ...)
  // SUMO's step and begin for this run: the scenario's, or the user's .sumocfg's when it sets them
  // (a step the configuration sets is honoured, never replaced: see resolveInputs).
  double sumo_step_s = 0.1;
  double sumo_begin_s = 0;
  // The vehicle --target follows: the id given, or a flow's first vehicle (F -> F.0).
  std::string target_vehicle;
  std::string target_note;      // for the user when the two differ ("" otherwise); not printed here
  double target_depart_s = -1;  // the followed vehicle's declared departure, -1 if unknown
  std::optional<sumo_net::RoadNetwork> network;
  // The network's projection to lon/lat; null when it is not geo-referenced (or not known).
  std::shared_ptr<const sumo_net::GeoProjection> geo;
  std::string traci_host;
  int traci_port = 0;
  // With --traci: the server's step length, known once connected (0 before, and without --traci).
  // The network of a --traci run without --net is filled in then too (net_path, network).
  double server_step_s = 0;
};

// Checks the combination of inputs and reads the network; throws InputError naming the culprit.
// An --osm file is converted into osm_cache_dir (default: DIR/sumo, where a rerun into the same
// DIR finds the conversion again), which is created if needed.
ResolvedInputs resolveInputs(const ChaseRequest& r, const std::string& osm_cache_dir = "");

// Sets in.geo from in.network; throws InputError when the network claims a projection that
// PROJ cannot invert (SUMO would refuse to load it too).
void resolveGeoProjection(ResolvedInputs& in);

// What the traffic source would ask SUMO to load; background trips it generates are written to
// sumo_dir and their paths appended to generated_routes.
TrafficRequest makeTrafficRequest(const ChaseRequest& r, const ResolvedInputs& in,
                                  const std::filesystem::path& sumo_dir,
                                  std::vector<std::string>& generated_routes);

// Starts the run's traffic in embedded SUMO as the run would (its generated trips go to
// scratch_dir) and closes it; throws InputError with SUMO's reason, or the run's message, for
// whatever the run's traffic start would refuse. Nothing to do for --trajectory or --traci (a
// server's simulation is the server's).
void checkRunTraffic(const ChaseRequest& r, const ResolvedInputs& in,
                     const std::filesystem::path& scratch_dir);

// The traffic source of the run; background trips it generates are written to sumo_dir and
// their paths appended to generated_routes. A TraCI source, once connected, checks the server's
// step and network against r and completes `in` with them (so `in` must outlive its start()).
std::unique_ptr<TrafficSource> makeTrafficSource(const ChaseRequest& r, ResolvedInputs& in,
                                                 const std::filesystem::path& sumo_dir,
                                                 std::vector<std::string>& generated_routes);

}  // namespace standoff::cosim
