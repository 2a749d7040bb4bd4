#pragma once
// The files in DIR/sumo/ with which plain `sumo -c DIR/sumo/run.sumocfg` replays a run's traffic.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cosim/traffic_source.h"

namespace standoff::cosim {

// What the replay configuration names. Paths may be relative to the current folder or absolute.
struct ReplaySpec {
  std::string net;
  std::vector<std::string> additionals;  // the user's additional-files (vTypes, ...)
  std::vector<std::string> routes;       // user's, generated, then the target's (order matters)
  double step_s = 0.1;
  double begin_s = 0;
  double end_s = 0;
  double time_to_teleport_s = 300;
  uint64_t seed = 1;
};

// DIR/sumo/run.sumocfg. Files inside the run folder (DIR, the parent of sumo_dir) are written
// relative to DIR/sumo, so that DIR can be moved; files outside it (the user's network, routes,
// the bundled network) stay absolute, so that moving DIR does not lose them.
void writeReplayConfig(const std::filesystem::path& sumo_dir, const ReplaySpec& spec);

// The path written for `file` in DIR/sumo/run.sumocfg (the rule above).
std::string replayPath(const std::filesystem::path& sumo_dir, const std::string& file);

// A route file holding the target car as it drove and as SUMO inserted it: its edges in order,
// the step it departed, its lane/position/speed rules and the speed factor SUMO drew for it.
void writeTargetRoute(const std::filesystem::path& path, const TrafficSource& source);

}  // namespace standoff::cosim
