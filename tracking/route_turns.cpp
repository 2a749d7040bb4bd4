#include "tracking/route_turns.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace standoff::tracking {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Routes whose times differ by less than this [s] (a centimetre at city speeds) are equally
// fast: a regular grid has many, and a router's choice among them is arbitrary.
constexpr double kTieSeconds = 1e-3;

double travelTime(const RoadLane& lane) { return lane.length_m / lane.speed_limit_mps; }

// The roads as a graph: a node per road (the lanes sharing RoadLane::road, or a lane with
// road -1 alone), an arc per road-to-road link through a junction.
struct RoadGraph {
  std::vector<int> node_of_lane;  // -1 for internal lanes
  int nodes = 0;
  struct Arc {
    int to;
    double seconds;  // the junction's path and the whole next road
  };
  std::vector<std::vector<Arc>> out;
  // Per lane and successor: the node the successor's path reaches (-1: none).
  std::vector<std::vector<int>> exit_node;
  std::vector<int> road_of_node;  // RoadLane::road, -1 for a lane that is a road of its own
  // Arcs numbered globally: arc k of node u is arc_offset[u] + k, arc_tail[g] is arc g's node;
  // in_arcs[v] lists those into v and in_position[g] is arc g's place in its head's list.
  std::vector<int> arc_offset, arc_tail, in_position;
  std::vector<std::vector<int>> in_arcs;
  int arcs = 0;

  int arcTo(int from, int to) const {
    for (std::size_t a = 0; a < out[from].size(); ++a)
      if (out[from][a].to == to) return static_cast<int>(a);
    return -1;
  }
};

RoadGraph buildGraph(const RoadMap& map) {
  RoadGraph g;
  g.node_of_lane.assign(map.laneCount(), -1);
  std::unordered_map<int, int> node_of_road;
  std::vector<double> seconds;  // the fastest lane of each road
  for (int i = 0; i < map.laneCount(); ++i) {
    const RoadLane& lane = map.lane(i);
    if (lane.internal) continue;
    int node = -1;
    if (lane.road >= 0) {
      const auto found = node_of_road.find(lane.road);
      if (found != node_of_road.end()) node = found->second;
    }
    if (node < 0) {
      node = g.nodes++;
      seconds.push_back(kInf);
      g.road_of_node.push_back(lane.road);
      if (lane.road >= 0) node_of_road.emplace(lane.road, node);
    }
    g.node_of_lane[i] = node;
    seconds[node] = std::min(seconds[node], travelTime(lane));
  }
  g.out.resize(g.nodes);
  g.exit_node.resize(map.laneCount());
  for (int i = 0; i < map.laneCount(); ++i) {
    const int from = g.node_of_lane[i];
    if (from < 0) continue;
    for (int next : map.lane(i).successors) {
      const JunctionPath path = junctionPath(map, next);
      const int to = path.exit >= 0 ? g.node_of_lane[path.exit] : -1;
      g.exit_node[i].push_back(to);
      if (to < 0) continue;
      const double cost = path.internal_s + seconds[to];
      const int a = g.arcTo(from, to);
      if (a < 0)
        g.out[from].push_back({to, cost});
      else
        g.out[from][a].seconds = std::min(g.out[from][a].seconds, cost);
    }
  }
  g.arc_offset.resize(g.nodes);
  g.in_arcs.resize(g.nodes);
  for (int u = 0; u < g.nodes; ++u) {
    g.arc_offset[u] = g.arcs;
    g.arcs += static_cast<int>(g.out[u].size());
  }
  g.in_position.resize(g.arcs);
  g.arc_tail.resize(g.arcs);
  for (int u = 0; u < g.nodes; ++u)
    for (std::size_t k = 0; k < g.out[u].size(); ++k) {
      g.arc_tail[g.arc_offset[u] + k] = u;
      std::vector<int>& in = g.in_arcs[g.out[u][k].to];
      g.in_position[g.arc_offset[u] + k] = static_cast<int>(in.size());
      in.push_back(g.arc_offset[u] + static_cast<int>(k));
    }
  return g;
}

// The routes through each pair of consecutive arcs (into node u, then out of it): pairs[u] is
// in_arcs[u].size() x out[u].size(), row-major.
using PairFlows = std::vector<std::vector<double>>;

// Brandes' accumulation of the fastest routes from every origin to every other road; flow[g]
// counts the routes through arc g, summed over the origins, and with_pairs also the pairs.
// Returns the origin count.
int accumulateFlows(const RoadGraph& g, double work_budget, bool with_pairs,
                    std::vector<double>& flow, PairFlows& pairs) {
  const int n = g.nodes;
  flow.assign(g.arcs, 0.0);
  pairs.assign(n, {});
  if (with_pairs)
    for (int u = 0; u < n; ++u) pairs[u].assign(g.in_arcs[u].size() * g.out[u].size(), 0.0);
  if (n == 0) return 0;
  std::vector<double> origin_flow(g.arcs);  // this origin's routes through each arc
  const double affordable = work_budget / static_cast<double>(n);
  const int origins = static_cast<int>(
      std::min<double>(n, std::max<double>(kMinRouteOrigins, std::floor(affordable))));

  std::vector<double> dist(n), paths(n), dependency(n);
  std::vector<std::vector<std::pair<int, int>>> preds(n);  // (node, arc index) on fastest routes
  std::vector<int> settled;
  settled.reserve(n);
  std::vector<char> done(n);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  for (int o = 0; o < origins; ++o) {
    // An even sample of the roads, the same for a network every time.
    const int origin = static_cast<int>(static_cast<long long>(o) * n / origins);
    std::fill(dist.begin(), dist.end(), kInf);
    std::fill(paths.begin(), paths.end(), 0.0);
    std::fill(dependency.begin(), dependency.end(), 0.0);
    std::fill(done.begin(), done.end(), 0);
    for (auto& p : preds) p.clear();
    std::fill(origin_flow.begin(), origin_flow.end(), 0.0);
    settled.clear();
    dist[origin] = 0;
    paths[origin] = 1;
    heap.push({0.0, origin});
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (done[u]) continue;
      done[u] = 1;
      settled.push_back(u);
      for (std::size_t a = 0; a < g.out[u].size(); ++a) {
        const int v = g.out[u][a].to;
        if (done[v]) continue;
        const double through = d + g.out[u][a].seconds;
        if (through < dist[v] - kTieSeconds) {
          dist[v] = through;
          paths[v] = paths[u];
          preds[v].assign(1, {u, static_cast<int>(a)});
          heap.push({through, v});
        } else if (through <= dist[v] + kTieSeconds) {
          paths[v] += paths[u];
          preds[v].push_back({u, static_cast<int>(a)});
        }
      }
    }
    // Every reached road but the origin is one route's destination.
    for (auto it = settled.rbegin(); it != settled.rend(); ++it) {
      const int w = *it;
      for (const auto& [v, a] : preds[w]) {
        const double share = paths[v] / paths[w] * (1.0 + dependency[w]);
        flow[g.arc_offset[v] + a] += share;
        origin_flow[g.arc_offset[v] + a] += share;
        dependency[v] += share;
      }
    }
    if (!with_pairs) continue;
    // The routes leaving u by arc k arrived by each of u's fastest predecessors in proportion
    // to the fastest paths to them (none arrive at the origin: they start there).
    for (const int u : settled) {
      const int out_degree = static_cast<int>(g.out[u].size());
      for (int k = 0; k < out_degree; ++k) {
        const double leaving = origin_flow[g.arc_offset[u] + k];
        if (!(leaving > 0)) continue;
        for (const auto& [p, a] : preds[u]) {
          const int row = g.in_position[g.arc_offset[p] + a];
          pairs[u][row * out_degree + k] += leaving * paths[p] / paths[u];
        }
      }
    }
  }
  return origins;
}

}  // namespace

std::string RouteTurnOptions::validate() const {
  if (!(route_weight >= 0 && route_weight <= 1)) return "route_weight must be in [0, 1]";
  if (!(pseudo_flow > 0 && std::isfinite(pseudo_flow))) return "pseudo_flow must be finite and > 0";
  if (!(heading_sigma_rad > 0 && heading_sigma_rad <= 10))
    return "heading_sigma_rad must be in (0, 10]";
  if (!(work_budget >= 1 && std::isfinite(work_budget))) return "work_budget must be >= 1";
  return "";
}

RouteFlows routeFlows(const RoadMap& map, const RouteTurnOptions& options) {
  const RoadGraph g = buildGraph(map);
  std::vector<double> arc_flow;
  PairFlows pairs;
  const int origins =
      accumulateFlows(g, options.work_budget, options.by_previous_road, arc_flow, pairs);
  RouteFlows flows;
  flows.lane.resize(map.laneCount());
  flows.lane_from.resize(map.laneCount());
  for (int i = 0; i < map.laneCount(); ++i) {
    const int from = g.node_of_lane[i];
    if (from < 0) continue;
    const std::vector<int>& exits = g.exit_node[i];
    const int out_degree = static_cast<int>(g.out[from].size());
    // The lane's successors that lead to the same road share its flow.
    auto perSuccessor = [&](auto&& arcFlow) {
      std::vector<double> f(exits.size(), 0.0);
      for (std::size_t k = 0; k < exits.size(); ++k) {
        if (exits[k] < 0) continue;
        const double same = static_cast<double>(std::count(exits.begin(), exits.end(), exits[k]));
        f[k] = arcFlow(g.arcTo(from, exits[k])) / origins / same;
      }
      return f;
    };
    flows.lane[i] = perSuccessor([&](int a) { return arc_flow[g.arc_offset[from] + a]; });
    if (!options.by_previous_road) continue;
    for (std::size_t row = 0; row < g.in_arcs[from].size(); ++row) {
      const int road = g.road_of_node[g.arc_tail[g.in_arcs[from][row]]];
      if (road < 0) continue;
      std::vector<double> f =
          perSuccessor([&](int a) { return pairs[from][row * out_degree + a]; });
      double total = 0;
      for (double x : f) total += x;
      if (total > 0) flows.lane_from[i].push_back({road, std::move(f)});
    }
  }
  return flows;
}

namespace {

// The blend of the routes' flows through a lane's successors with its heading prior.
std::vector<double> blendedShares(const std::vector<double>& flow,
                                  const std::vector<double>& heading,
                                  const RouteTurnOptions& options) {
  double routes = 0;
  for (double f : flow) routes += f;
  const double trust =
      routes > 0 ? options.route_weight * routes / (routes + options.pseudo_flow) : 0.0;
  std::vector<double> share(heading.size());
  for (std::size_t k = 0; k < share.size(); ++k)
    share[k] = (routes > 0 ? trust * flow[k] / routes : 0.0) + (1.0 - trust) * heading[k];
  return share;
}

}  // namespace

void addRouteTurnShares(RoadMap& map, const RouteTurnOptions& options) {
  if (const std::string bad = options.validate(); !bad.empty())
    throw std::invalid_argument("RouteTurnOptions: " + bad);
  if (!(options.route_weight > 0)) return;
  const RouteFlows flows = routeFlows(map, options);
  for (int i = 0; i < map.laneCount(); ++i) {
    const RoadLane& lane = map.lane(i);
    const int n = static_cast<int>(lane.successors.size());
    if (lane.internal || n == 0) continue;
    std::vector<int> next(n);
    std::vector<double> heading(n);
    headingTurnPrior(map, i, options.heading_sigma_rad, n, next.data(), heading.data());
    std::vector<double> share = blendedShares(flows.lane[i], heading, options);
    std::vector<RoadLane::TurnShareFrom> share_from;
    for (const RouteFlows::From& from : flows.lane_from[i])
      share_from.push_back({from.road, blendedShares(from.flow, share, options)});
    map.setTurnShares(i, std::move(share), std::move(share_from));
  }
}

}  // namespace standoff::tracking
