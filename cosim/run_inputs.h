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
#include "sumo_net/road_network.h"

namespace standoff::cosim {

// The inputs of a run, resolved: which network, which traffic, which target.
struct ResolvedInputs {
  std::string net_path;  // may be empty (trajectory replay without --net)
  std::vector<std::string> user_routes;
  std::optional<sumo_net::RoadNetwork> network;
  std::string traci_host;
  int traci_port = 0;
  // With --traci: the server's step length, known once connected (0 before, and without --traci).
  // The network of a --traci run without --net is filled in then too (net_path, network).
  double server_step_s = 0;
};

// Checks the combination of inputs and reads the network; throws InputError naming the culprit.
ResolvedInputs resolveInputs(const ChaseRequest& r);

// The traffic source of the run; background trips it generates are written to sumo_dir and
// their paths appended to generated_routes. A TraCI source, once connected, checks the server's
// step and network against r and completes `in` with them (so `in` must outlive its start()).
std::unique_ptr<TrafficSource> makeTrafficSource(const ChaseRequest& r, ResolvedInputs& in,
                                                 const std::filesystem::path& sumo_dir,
                                                 std::vector<std::string>& generated_routes);

}  // namespace standoff::cosim
