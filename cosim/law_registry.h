#pragma once
// Name -> factory for the guidance laws. A new law is one file (a GuidanceLaw) plus one line in
// the table of law_registry.cpp (and its key in the Law enum).
#include <memory>

#include "cosim/agent_config.h"
#include "cosim/guidance_law.h"

namespace standoff::cosim {

// The law `config.law` for one agent, its workspace sized for config's team and horizon (an
// External law: config.law_factory's). Throws std::invalid_argument for a law without a
// registration or factory.
std::unique_ptr<GuidanceLaw> makeGuidanceLaw(const AgentConfig& config);

}  // namespace standoff::cosim
