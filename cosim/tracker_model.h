#pragma once
// The target estimators the tracker registry (cosim/tracker_registry.h) knows; the key of an
// estimator's registration, and its name in the scenario and the outputs.
#include <optional>
#include <string_view>

namespace standoff::cosim {

enum class TrackerModel {
  Singer,  // tracking::EkfTracker: EKF on the Singer model, track fusion, Singer prediction
};

// The registered name ("singer"), "?" for a model without a registration.
const char* trackerModelName(TrackerModel model);
// The model registered under `name`; nullopt for a name no estimator has.
std::optional<TrackerModel> parseTrackerModel(std::string_view name);
// The registered names, comma-separated, for messages that list the choices.
const char* trackerModelNames();

}  // namespace standoff::cosim
