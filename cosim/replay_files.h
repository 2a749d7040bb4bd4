#pragma once
// The files in DIR/sumo/ with which plain `sumo -c DIR/sumo/run.sumocfg` replays a run's traffic.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/scenario.h"
#include "cosim/traffic_source.h"

namespace standoff::cosim {

// DIR/sumo/run.sumocfg naming the network and route files, SUMO's step, teleport and seed options.
void writeReplayConfig(const std::filesystem::path& sumo_dir, const std::string& net,
                       const std::vector<std::string>& routes, const Scenario& s, uint64_t seed,
                       double end_time);
// A route file holding the target car as it drove (its edges in order, its departure).
void writeTargetRoute(const std::filesystem::path& path, const TrafficSource& source);

}  // namespace standoff::cosim
