#include "cosim/run_road_map.h"

#include <stdexcept>

#include "cosim/errors.h"
#include "sumo_net/road_map_builder.h"

namespace standoff::cosim {

std::shared_ptr<const tracking::RoadMap> runRoadMap(const Scenario& s, const ResolvedInputs& in) {
  if (s.tracker.model != TrackerModel::Road || !in.network) return nullptr;
  try {
    return std::make_shared<const tracking::RoadMap>(sumo_net::buildRoadMap(*in.network));
  } catch (const std::invalid_argument& e) {
    throw InputError(in.net_path +
                     ": cannot make the road tracker's map (tracking.model = road): " + e.what());
  }
}

std::string trackerFallbackNote(TrackerModel wanted, TrackerModel flown) {
  if (wanted == flown) return "";
  return std::string("tracking.model = ") + trackerModelName(wanted) +
         " needs a road network and this run has none (give --net): its UAVs track with " +
         trackerModelName(flown);
}

}  // namespace standoff::cosim
