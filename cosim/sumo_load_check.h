#pragma once
// `standoff run --check` asks SUMO itself whether it accepts the run's inputs.
#include "cosim/traffic_source.h"

namespace standoff::cosim {

// Starts embedded SUMO with the arguments the run would use (without a log file) and closes it at
// once. Throws TrafficInputError quoting SUMO's reason ("SUMO cannot load the inputs: Error: ...")
// if SUMO refuses the network, routes or additional files.
void checkSumoLoads(const TrafficRequest& request);

}  // namespace standoff::cosim
