#pragma once
// The guidance module's runtime options from its scenario sections (guidance_keys.h): the one
// place where the nmpc, lvfg, uav and standoff keys become NmpcOptions and LvfgOptions, used by
// cosim's agentConfig and by the benchmarks that fly "the default scenario".
#include "guidance/guidance_keys.h"
#include "guidance/lvfg.h"
#include "guidance/nmpc_options.h"

namespace standoff::guidance {

// Ts: the control period (the scenario's control.Ts).
NmpcOptions nmpcOptions(const NmpcSection& nmpc, const UavSection& uav,
                        const StandoffSection& standoff, double Ts);
LvfgOptions lvfgOptions(const LvfgSection& lvfg, const UavSection& uav,
                        const StandoffSection& standoff);

}  // namespace standoff::guidance
