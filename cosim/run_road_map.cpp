#include "cosim/run_road_map.h"

#include <stdexcept>
#include <utility>

#include "cosim/errors.h"
#include "sumo_net/road_map_builder.h"
#include "tracking/route_turns.h"

namespace standoff::cosim {

std::shared_ptr<const tracking::RoadMap> runRoadMap(const Scenario& s, const ResolvedInputs& in) {
  if (s.tracker.model != TrackerModel::Road || !in.network) return nullptr;
  try {
    tracking::RoadMap map = sumo_net::buildRoadMap(*in.network);
    if (!(s.tracker.route_turns > 0))
      return std::make_shared<const tracking::RoadMap>(std::move(map));
    tracking::RouteTurnOptions turns;
    turns.route_weight = s.tracker.route_turns;
    turns.by_previous_road = s.tracker.route_history;
    tracking::addRouteTurnShares(map, turns);
    return std::make_shared<const tracking::RoadMap>(std::move(map));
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
