#pragma once
// `standoff run --sumo-gui`: the chase's traffic runs in a sumo-gui that standoff starts and
// drives through libtraci, as `--traci` drives a server; the UAVs, the fused estimate and the
// standoff circle are drawn into it (POIs and a polygon per law), and its view follows the car.
#include <memory>
#include <string>

#include "cosim/chase_loop.h"
#include "cosim/traffic_source.h"

namespace standoff::cosim {

// "" when sumo-gui can be shown here, else why not (no display, no sumo-gui on PATH).
std::string sumoGuiRefusal();

// Starts sumo-gui on the request's traffic with a TraCI port, and attaches to it once it
// listens. The source owns the sumo-gui process: closing the source ends it.
std::unique_ptr<TrafficSource> makeSumoGuiSource(const TrafficRequest& request);

// Draws every law's UAVs, fused estimate and standoff circle (radius rd_m) into the sumo-gui
// the source drives, each control step. Throws SimulationError when sumo-gui refuses.
std::unique_ptr<ChaseObserver> makeSumoGuiOverlay(double rd_m, const std::string& target_id);

}  // namespace standoff::cosim
