#pragma once
// Whether a SUMO server reached with --traci fits the run: its step must divide control.Ts, and
// its network must be one we can read (its own net-file, or --net, which must be the same
// network). Checked once connected, before the run touches the simulation.
#include <string>

#include "cosim/chase.h"
#include "cosim/run_inputs.h"
#include "cosim/traffic_source.h"

namespace standoff::cosim {

// Server steps per control step, or throws InputError naming the address and both lengths.
int serverStepsPerControlStep(const ServerFacts& server, double control_ts_s);

// Checks the server against the request and fills in.net_path, in.network and in.server_step_s.
// Throws InputError (exit 2) naming the address and the network files.
void acceptTraciServer(const ChaseRequest& r, const ServerFacts& server, ResolvedInputs& in);

}  // namespace standoff::cosim
