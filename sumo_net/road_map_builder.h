#pragma once
// The trackers' road map (tracking::RoadMap, plain geometry) from a SUMO network: every lane a
// passenger car may use, the junctions' internal lanes among them (flagged internal), the
// successors from the network's <connection>s (approach -> via internal lane -> exit, and the
// internal lanes' own connections), the junction each lane ends at, and the traffic lights.
#include "sumo_net/road_network.h"
#include "tracking/road_map.h"

namespace standoff::sumo_net {

// Throws std::runtime_error naming the network when it has no passenger lane.
tracking::RoadMap buildRoadMap(const RoadNetwork& net);

}  // namespace standoff::sumo_net
