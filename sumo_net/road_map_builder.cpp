#include "sumo_net/road_map_builder.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace standoff::sumo_net {
namespace {

// Junction-internal lanes cars drive on; crossings and walking areas are for pedestrians.
bool drivable(const Edge& edge) {
  return edge.function.empty() || edge.function == "normal" || edge.function == "internal";
}

bool hasTwoDistinctPoints(const std::vector<Eigen::Vector2d>& shape) {
  for (std::size_t i = 1; i < shape.size(); ++i)
    if ((shape[i] - shape[0]).norm() > 1e-9) return true;
  return false;
}

// SUMO's link states (the connection's state attribute) as the trackers see them. A light's
// links (o, O) count as major: while the light runs, it says who goes (road_signals.h).
tracking::LinkPriority priorityOf(char state) {
  switch (state) {
    case 'm':
    case '=':
      return tracking::LinkPriority::Minor;
    case 's':
    case 'w':
      return tracking::LinkPriority::Stop;
    default:
      return tracking::LinkPriority::Major;
  }
}

// ":J1_0" -> "J1": SUMO names internal edges after their junction and a link index.
std::string junctionOfInternal(const std::string& edge_id) {
  const std::size_t underscore = edge_id.rfind('_');
  if (edge_id.size() < 2 || edge_id[0] != ':' || underscore == std::string::npos) return {};
  return edge_id.substr(1, underscore - 1);
}

}  // namespace

tracking::RoadMap buildRoadMap(const RoadNetwork& net) {
  std::unordered_map<std::string, int> junction_index;
  std::vector<tracking::RoadJunction> junctions;
  for (const Junction& j : net.junctions) {
    junction_index.emplace(j.id, static_cast<int>(junctions.size()));
    junctions.push_back({j.position, j.type.find("traffic_light") != std::string::npos});
  }

  std::unordered_map<std::string, int> lane_index;
  std::vector<tracking::RoadLane> lanes;
  int road_count = 0;
  for (const Edge& edge : net.edges) {
    if (!drivable(edge)) continue;
    ++road_count;
    const std::string junction = edge.internal ? junctionOfInternal(edge.id) : edge.to_junction;
    const auto found = junction_index.find(junction);
    for (const Lane& lane : edge.lanes) {
      // Zero-length internal lanes exist (coincident junction corners); connections that run
      // through one skip it (below).
      if (!lane.passenger_allowed || !hasTwoDistinctPoints(lane.shape)) continue;
      tracking::RoadLane road;
      road.id = lane.id;
      road.points = lane.shape;
      road.speed_limit_mps = lane.speed_mps;
      road.width_m = lane.width_m;
      road.internal = edge.internal;
      road.end_junction = found != junction_index.end() ? found->second : -1;
      road.road = road_count - 1;
      lane_index.emplace(lane.id, static_cast<int>(lanes.size()));
      lanes.push_back(std::move(road));
    }
  }
  if (lanes.empty())
    throw std::runtime_error("road network '" + net.path + "': no lane a passenger car may use");

  // A link joined twice (networks without internal lanes) takes the stricter of the two states
  // (LinkPriority's order: Major, Minor, Stop), whatever the order of the connections.
  auto link = [&](int from, int to, char state) {
    tracking::RoadLane& lane = lanes[from];
    const auto known = std::find(lane.successors.begin(), lane.successors.end(), to);
    if (known != lane.successors.end()) {
      tracking::LinkPriority& priority = lane.link_priority[known - lane.successors.begin()];
      priority = std::max(priority, priorityOf(state));
      return;
    }
    lane.successors.push_back(to);
    lane.link_priority.push_back(priorityOf(state));
  };
  // The state of the link into each internal lane. A car that entered the junction with the
  // right of way (or under a light) does not brake again at an internal junction's minor link
  // (SUMO: MSLink::lastWasContMajor): only one that entered yielding does.
  std::unordered_map<std::string, char> entry_state;
  for (const Connection& c : net.connections)
    if (!c.via.empty()) entry_state.emplace(c.via, c.state);
  auto stateOf = [&](const Connection& c) {
    if (priorityOf(c.state) == tracking::LinkPriority::Major || c.from.empty() || c.from[0] != ':')
      return c.state;
    const auto entry = entry_state.find(c.fromLaneId());
    return entry == entry_state.end() || priorityOf(entry->second) != tracking::LinkPriority::Major
               ? c.state
               : 'M';
  };
  for (const Connection& c : net.connections) {
    const auto from = lane_index.find(c.fromLaneId());
    if (from == lane_index.end()) continue;
    const auto via = c.via.empty() ? lane_index.end() : lane_index.find(c.via);
    const auto to = lane_index.find(c.toLaneId());
    if (via != lane_index.end())
      link(from->second, via->second, stateOf(c));
    else if (to != lane_index.end())
      link(from->second, to->second, stateOf(c));
  }
  // Every link major: say nothing (RoadLane::link_priority empty).
  for (tracking::RoadLane& lane : lanes)
    if (std::all_of(lane.link_priority.begin(), lane.link_priority.end(),
                    [](tracking::LinkPriority p) { return p == tracking::LinkPriority::Major; }))
      lane.link_priority.clear();
  return tracking::RoadMap(std::move(lanes), std::move(junctions));
}

}  // namespace standoff::sumo_net
