#include "sumo_net/random_trips.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "common/atomic_file.h"
#include "sumo_net/xml_text.h"

namespace standoff::sumo_net {

std::string TripOptions::validate() const {
  if (!std::isfinite(begin_s)) return "begin_s must be finite";
  if (!std::isfinite(end_s) || end_s < begin_s) return "end_s must be finite and >= begin_s";
  if (!(period_s > 0) || !std::isfinite(period_s)) return "period_s must be positive";
  if ((end_s - begin_s) / period_s > kMaxTrips)
    return "period_s too small: more than 1e6 trips between begin_s and end_s";
  if (!(min_distance_m >= 0)) return "min_distance_m must be >= 0";
  if (max_tries < 1) return "max_tries must be >= 1";
  if (id_prefix.empty()) return "id_prefix must not be empty";
  return {};
}

Eigen::Vector2d edgeMidpoint(const Edge& edge) {
  if (edge.lanes.empty() || edge.lanes.front().shape.empty()) return Eigen::Vector2d::Zero();
  const auto& shape = edge.lanes.front().shape;
  double total = 0;
  for (size_t i = 1; i < shape.size(); ++i) total += (shape[i] - shape[i - 1]).norm();
  double remaining = total / 2;
  for (size_t i = 1; i < shape.size(); ++i) {
    const double step = (shape[i] - shape[i - 1]).norm();
    if (step >= remaining && step > 0)
      return shape[i - 1] + (shape[i] - shape[i - 1]) * (remaining / step);
    remaining -= step;
  }
  return shape.back();
}

std::vector<Trip> makeRandomTrips(const RoadNetwork& net, const TripOptions& options,
                                  uint64_t seed) {
  if (const std::string problem = options.validate(); !problem.empty())
    throw std::invalid_argument("TripOptions: " + problem);
  const std::vector<const Edge*> edges = net.passengerEdges();
  std::vector<Trip> trips;
  if (edges.size() < 2) return trips;
  std::vector<Eigen::Vector2d> midpoints;
  midpoints.reserve(edges.size());
  for (const Edge* edge : edges) midpoints.push_back(edgeMidpoint(*edge));

  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, edges.size() - 1);
  const double min_distance_sq = options.min_distance_m * options.min_distance_m;
  // Departures by index, not by accumulation, so long horizons do not drift.
  for (long k = 0;; ++k) {
    const double depart = options.begin_s + static_cast<double>(k) * options.period_s;
    if (depart >= options.end_s) break;
    for (int attempt = 0; attempt < options.max_tries; ++attempt) {
      const size_t from = pick(rng);
      const size_t to = pick(rng);
      if (from == to || (midpoints[from] - midpoints[to]).squaredNorm() < min_distance_sq) continue;
      trips.push_back(
          {options.id_prefix + std::to_string(k), edges[from]->id, edges[to]->id, depart});
      break;
    }
  }
  return trips;
}

void writeRandomTrips(const RoadNetwork& net, const TripOptions& options, uint64_t seed,
                      const std::string& path) {
  const std::vector<Trip> trips = makeRandomTrips(net, options, seed);
  common::AtomicFile file(path);
  {
    std::ofstream out(file.temporaryPath(), std::ios::trunc);
    if (!out) throw std::runtime_error("trips file '" + path + "': cannot be written");
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<!-- random trips from " << xmlEscaped(net.path) << ", seed " << seed << " -->\n";
    out << "<routes>\n";
    char depart[32];
    for (const Trip& trip : trips) {
      std::snprintf(depart, sizeof depart, "%.2f", trip.depart_s);
      out << "    <trip id=\"" << xmlEscaped(trip.id) << "\" depart=\"" << depart << "\" from=\""
          << xmlEscaped(trip.from_edge) << "\" to=\"" << xmlEscaped(trip.to_edge)
          << "\" departLane=\"best\" departSpeed=\"max\"/>\n";
    }
    out << "</routes>\n";
    out.flush();
    if (!out) throw std::runtime_error("trips file '" + path + "': write failed");
  }
  try {
    file.commit();
  } catch (const common::WriteError&) {
    throw std::runtime_error("trips file '" + path + "': cannot be renamed into place");
  }
}

std::vector<std::string> randomPassengerEdgeOrder(const RoadNetwork& net, uint64_t seed) {
  std::vector<std::string> ids;
  for (const Edge* edge : net.passengerEdges()) ids.push_back(edge->id);
  std::mt19937_64 rng(seed);
  std::shuffle(ids.begin(), ids.end(), rng);
  return ids;
}

}  // namespace standoff::sumo_net
