#pragma once
// The road tracker's traffic lights (tracking/road_signals.h): the fixed-time programs SUMO ran
// when the chase began, on the lanes of the run's road map. Built once per run, shared by every
// agent.
#include <memory>
#include <vector>

#include "cosim/scenario.h"
#include "cosim/traffic_source.h"
#include "tracking/road_map.h"
#include "tracking/road_signals.h"

namespace standoff::cosim {

// Null unless the scenario predicts with the lights (tracking.signals), there is a road map and
// at least one of its links is controlled by a reported program. A link whose lanes the map
// does not have (a footpath, a lane closed to cars) is skipped, and so is a light whose program
// is malformed: the prediction then treats its junction as one without a light.
std::shared_ptr<const tracking::RoadSignals> runSignals(const Scenario& s,
                                                        const tracking::RoadMap* map,
                                                        const std::vector<SignalFacts>& lights);

}  // namespace standoff::cosim
