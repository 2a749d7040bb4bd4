#pragma once
// `standoff run --check` asks SUMO itself whether it accepts the run's inputs and starts its
// traffic.
#include <string>

#include "cosim/traffic_source.h"

namespace standoff::cosim {

// Starts the run's traffic in embedded SUMO exactly as the run would (the same arguments, without
// a log file; the warm-up; the target's departure: a random car on a long enough route, or the
// followed vehicle), then closes it. Throws TrafficInputError quoting SUMO's reason ("SUMO cannot
// load the inputs: Error: ...") if SUMO refuses the network, routes or additional files, and
// with the run's message for everything else the run's traffic start refuses.
void checkTrafficStarts(const TrafficRequest& request);

// What SUMO's failure while the traffic starts says as bad input, the way --check words it: the
// user's files are what SUMO refused ("SUMO could not load: X" -> "SUMO cannot load the inputs:
// X"; anything else unchanged).
inline TrafficInputError trafficStartRefusal(const SimulationError& e) {
  const std::string what = e.what();
  const std::string load_prefix = "SUMO could not load: ";
  if (what.rfind(load_prefix, 0) == 0)
    return TrafficInputError("SUMO cannot load the inputs: " + what.substr(load_prefix.size()));
  return TrafficInputError(what);
}

}  // namespace standoff::cosim
