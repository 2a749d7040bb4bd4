#pragma once
// The target estimators the tracker registry (cosim/tracker_registry.h) knows: the key of an
// estimator's registration, and its name in the scenario (`tracking.model`) and the outputs.
#include "options/enum_names.h"

namespace standoff::cosim {

enum class TrackerModel {
  Singer,  // tracking::EkfTracker: EKF on the Singer model, track fusion, Singer prediction
  Road,    // tracking::RoadTracker: road-constrained IMM on the network's lanes, road prediction
};

// The one table of the models' names (options/enum_names.h gives toString and parse).
inline constexpr options::EnumName<TrackerModel> kTrackerModelNames[] = {
    {TrackerModel::Singer, "singer"},
    {TrackerModel::Road, "road"},
};
constexpr const auto& enumNames(TrackerModel) { return kTrackerModelNames; }

// How the road tracker predicts the car (`tracking.prediction`): along the lanes and through the
// junctions, or by the Singer model from its road-constrained estimate.
enum class TrackerPrediction { Road, Singer };
inline constexpr options::EnumName<TrackerPrediction> kTrackerPredictionNames[] = {
    {TrackerPrediction::Road, "road"},
    {TrackerPrediction::Singer, "singer"},
};
constexpr const auto& enumNames(TrackerPrediction) { return kTrackerPredictionNames; }

// The model's name ("singer"); "?" for a value outside the table.
inline const char* trackerModelName(TrackerModel model) { return options::enumToString(model); }

// The model the agents fly when the scenario asks for `wanted`: road needs the run's road map,
// and without one (a run without a network) there is nothing to constrain to: singer.
inline TrackerModel flownTrackerModel(TrackerModel wanted, bool has_road_map) {
  return wanted == TrackerModel::Road && !has_road_map ? TrackerModel::Singer : wanted;
}

}  // namespace standoff::cosim
