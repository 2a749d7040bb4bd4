#include "cosim/run_signals.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace standoff::cosim {
namespace {

int successorOf(const tracking::RoadMap& map, int from,
                const std::unordered_map<std::string, int>& lanes, const std::string& id) {
  if (id.empty()) return -1;
  const auto found = lanes.find(id);
  if (found == lanes.end()) return -1;
  const std::vector<int>& next = map.lane(from).successors;
  return std::find(next.begin(), next.end(), found->second) != next.end() ? found->second : -1;
}

}  // namespace

std::shared_ptr<const tracking::RoadSignals> runSignals(const Scenario& s,
                                                        const tracking::RoadMap* map,
                                                        const std::vector<SignalFacts>& lights) {
  if (!s.tracker.signals || !map || lights.empty()) return nullptr;
  std::unordered_map<std::string, int> lanes;
  lanes.reserve(map->laneCount());
  for (int i = 0; i < map->laneCount(); ++i) lanes.emplace(map->lane(i).id, i);

  auto signals = std::make_shared<tracking::RoadSignals>(map->laneCount());
  int controlled = 0;
  for (const SignalFacts& light : lights) {
    tracking::SignalProgram program;
    program.id = light.id;
    for (const SignalFacts::Phase& phase : light.phases)
      program.phases.push_back({phase.duration_s, phase.state});
    program.phase_at_start = light.phase;
    program.remaining_at_start_s = light.remaining_s;
    int index = -1;
    try {
      index = signals->addProgram(std::move(program));
    } catch (const std::invalid_argument&) {
      continue;
    }
    for (const SignalFacts::Link& link : light.links) {
      const auto from = lanes.find(link.from_lane);
      if (from == lanes.end()) continue;
      // The map's successor is the junction's internal lane when the network has them.
      int next = successorOf(*map, from->second, lanes, link.via_lane);
      if (next < 0) next = successorOf(*map, from->second, lanes, link.to_lane);
      if (next < 0) continue;
      signals->control(*map, from->second, next, index, link.index);
      ++controlled;
    }
  }
  if (controlled == 0) return nullptr;
  return signals;
}

}  // namespace standoff::cosim
