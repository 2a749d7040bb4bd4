#pragma once
// Background traffic like SUMO's randomTrips.py: one trip every period between two random
// passenger edges at least a minimum straight-line distance apart. SUMO routes the trips itself at
// insertion (unreachable ones are dropped with a warning under --ignore-route-errors).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sumo_net/road_network.h"

namespace standoff::sumo_net {

// At most this many trips per call: more would take minutes to write and SUMO gigabytes to load.
constexpr double kMaxTrips = 1e6;

struct TripOptions {
  double begin_s = 0;            // first departure
  double end_s = 600;            // departures strictly before this time
  double period_s = 2.0;         // one trip every period (randomTrips -p)
  double min_distance_m = 300;   // straight line between the edges' midpoints (osmWebWizard: 300)
  int max_tries = 100;           // draws per trip before it is skipped (randomTrips: 100)
  std::string id_prefix = "bg";  // trip ids are prefix + index

  // Empty if valid (including at most kMaxTrips departures), else the first bad field and why.
  std::string validate() const;
};

struct Trip {
  std::string id;
  std::string from_edge;
  std::string to_edge;
  double depart_s = 0;
};

// Midpoint (by arc length) of the edge's first lane; the origin for an edge without lanes.
Eigen::Vector2d edgeMidpoint(const Edge& edge);

// The trips, sorted by departure; deterministic for a seed. Throws std::invalid_argument on
// invalid options. Fewer trips than periods if some could not find a distant enough destination;
// none if the network has fewer than two passenger edges.
std::vector<Trip> makeRandomTrips(const RoadNetwork& net, const TripOptions& options,
                                  uint64_t seed);

// Writes makeRandomTrips() as a SUMO <routes> file of <trip .../> (departLane="best",
// departSpeed="max"), via a temporary file renamed into place. Throws std::runtime_error naming
// the file if it cannot be written.
void writeRandomTrips(const RoadNetwork& net, const TripOptions& options, uint64_t seed,
                      const std::string& path);

// Ids of all passenger edges in a seed-determined random order (for picking routes).
std::vector<std::string> randomPassengerEdgeOrder(const RoadNetwork& net, uint64_t seed);

}  // namespace standoff::sumo_net
