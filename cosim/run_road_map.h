#pragma once
// The road tracker's view of the run's network: built once per run from the network the inputs
// resolved to (--net, --sumocfg, --osm, or a TraCI server's), shared by every agent.
#include <memory>
#include <string>

#include "cosim/run_inputs.h"
#include "cosim/scenario.h"
#include "tracking/road_map.h"

namespace standoff::cosim {

// The map when the scenario tracks with the road model and the run has a network; null
// otherwise. Throws InputError naming the network when its lanes cannot make a road map.
std::shared_ptr<const tracking::RoadMap> runRoadMap(const Scenario& s, const ResolvedInputs& in);

// What the user is told when the agents fly another tracker than the scenario asks for
// (flownTrackerModel: road without a network); "" when they fly the one asked for.
std::string trackerFallbackNote(TrackerModel wanted, TrackerModel flown);

}  // namespace standoff::cosim
