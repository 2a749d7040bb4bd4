#include "cosim/tracker_registry.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "tracking/ekf_tracker.h"
#include "tracking/road_tracker.h"

namespace standoff::cosim {
namespace {

using Factory = std::unique_ptr<tracking::TargetTracker> (*)(const AgentConfig&);

struct Registration {
  TrackerModel key;
  Factory factory;
};

std::unique_ptr<tracking::TargetTracker> makeSinger(const AgentConfig& c) {
  // One fusion takes at most the team's other members.
  return std::make_unique<tracking::EkfTracker>(c.ekf, c.team_size - 1);
}

std::unique_ptr<tracking::TargetTracker> makeRoad(const AgentConfig& c) {
  if (!c.road_map) throw std::invalid_argument("the road tracker needs a road map");
  tracking::RoadTrackerOptions options = c.road_tracker;
  // The off-road mode is the Singer EKF exactly as the scenario configures it (and its period
  // is the road models' too).
  options.off_road = c.ekf;
  return std::make_unique<tracking::RoadTracker>(c.road_map, options, c.team_size - 1,
                                                 c.road_signals);
}

// One line per estimator (its name is in the TrackerModel table, cosim/tracker_model.h).
constexpr Registration kTrackers[] = {
    {TrackerModel::Singer, &makeSinger},
    {TrackerModel::Road, &makeRoad},
};

const Registration* find(TrackerModel model) {
  for (const Registration& r : kTrackers)
    if (r.key == model) return &r;
  return nullptr;
}

}  // namespace

std::unique_ptr<tracking::TargetTracker> makeTargetTracker(const AgentConfig& config) {
  const Registration* r = find(config.tracker);
  if (!r)
    throw std::invalid_argument("no target tracker registered for key " +
                                std::to_string(static_cast<int>(config.tracker)));
  return r->factory(config);
}

}  // namespace standoff::cosim
