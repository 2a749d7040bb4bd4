#pragma once
// The buildings that can hide the car from the radars (radar.occlusion), from the run's inputs:
// an --osm file's buildings through polyconvert, the polygons among a .sumocfg's additional
// files, or, for a network that comes without any (the bundled one, a --net, a .sumocfg without
// building polygons), blocks generated between its roads. Resolved with the inputs, before the
// output folder is touched, so that bad building data is bad input.
#include <memory>
#include <string>

#include "cosim/chase.h"
#include "cosim/run_inputs.h"
#include "tracking/line_of_sight.h"

namespace standoff::cosim {

struct RunBuildings {
  std::shared_ptr<const tracking::BuildingMap> map;  // null without radar.occlusion
  std::string source;  // "osm", "sumocfg" or "generated"; "" without occlusion
  std::string note;    // for the user when the buildings were generated; "" otherwise
};

// Throws InputError naming the file when building data cannot be read, and when occlusion is
// asked for without a road network to put buildings on (a --trajectory without --net, a TraCI
// server's network before it is known).
RunBuildings runBuildings(const ChaseRequest& r, const ResolvedInputs& in,
                          const std::string& osm_cache_dir);

}  // namespace standoff::cosim
