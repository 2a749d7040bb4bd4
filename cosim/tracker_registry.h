#pragma once
// Name -> factory for the target estimators behind tracking::TargetTracker. A new estimator is
// one file (a TargetTracker) plus one line in the table of tracker_registry.cpp (and its key in
// the TrackerModel enum).
#include <memory>

#include "cosim/agent_config.h"
#include "tracking/target_tracker.h"

namespace standoff::cosim {

// The estimator `config.tracker` for one agent, its workspace sized for config's team.
// Throws std::invalid_argument for a model without a registration.
std::unique_ptr<tracking::TargetTracker> makeTargetTracker(const AgentConfig& config);

}  // namespace standoff::cosim
