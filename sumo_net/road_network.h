#pragma once
// Road geometry of a SUMO network, read straight from the .net.xml(.gz) file: lane shapes for
// drawing and the passenger-usable edges for picking routes and background trips. No libsumo here,
// so the renderer can draw a finished run without a simulation.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace standoff::sumo_net {

struct Lane {
  std::string id;
  std::vector<Eigen::Vector2d> shape;  // SUMO network coordinates, metres
  double width_m = 3.2;
  double speed_mps = 13.9;
  bool passenger_allowed = true;
};

struct Edge {
  std::string id;
  std::string type;      // SUMO edge type (may be empty)
  std::string function;  // SUMO's function attribute: empty (normal), internal, crossing, ...
  std::string from_junction, to_junction;  // empty for internal edges
  int priority = -1;
  double length_m = 0;             // of its first lane
  double speed_mps = 0;            // maximum over its lanes
  bool internal = false;           // function="internal" (ids starting with ':')
  bool passenger_allowed = false;  // at least one lane allows vClass passenger
  std::vector<Lane> lanes;
};

struct Junction {
  std::string id;
  std::string type;  // priority, traffic_light, ...
  Eigen::Vector2d position{0, 0};
  std::vector<Eigen::Vector2d> shape;  // polygon; may be empty
};

// A <connection>: lane from_lane of edge `from` continues into lane to_lane of edge `to`,
// through the internal lane `via` when the network has internal links (empty otherwise).
struct Connection {
  std::string from, to;
  int from_lane = 0, to_lane = 0;
  std::string via;  // a lane id
  // The traffic light that controls it and its index in the light's state string; empty / -1
  // for an uncontrolled connection.
  std::string tl;
  int link_index = -1;
  // SUMO's link state when no light runs it: M (major: has the right of way), m (minor: yields),
  // = (equal: right before left), s (stop sign), w (all-way stop), o / O (a light's links).
  char state = 'M';

  // The ids of the lanes it joins (SUMO names a lane <edge>_<index>).
  std::string fromLaneId() const { return from + "_" + std::to_string(from_lane); }
  std::string toLaneId() const { return to + "_" + std::to_string(to_lane); }
};

// The network's <location>: how its coordinates came from the input's. A network converted from
// geographic data (an OSM import) keeps its projection: network x, y = projected x, y + offset.
struct NetworkLocation {
  Eigen::Vector2d net_offset{0, 0};
  // origBoundary: the input's extent, lon/lat degrees (xmin, ymin, xmax, ymax) for geographic
  // input; empty when the network does not give it.
  std::vector<double> orig_boundary;
  // projParameter: a PROJ definition ("+proj=utm +zone=32 ..."); "!" or empty when the network
  // is not geo-referenced (netgenerate's, or hand-written ones).
  std::string proj_parameter;

  // Whether the projection is a PROJ definition (SUMO's other values, "!" = none and "-" = its
  // own simple projection, are not).
  bool geoReferenced() const;
};

struct RoadNetwork {
  std::string path;
  std::array<double, 4> boundary_m{0, 0, 0, 0};  // convBoundary: xmin, ymin, xmax, ymax
  NetworkLocation location;
  std::vector<Edge> edges;  // internal edges included (flagged)
  std::vector<Junction> junctions;
  std::vector<Connection> connections;  // internal edges' own connections included

  int nonInternalEdgeCount() const;
  std::vector<const Edge*> passengerEdges() const;  // non-internal, passenger-allowed
};

// Reads a .net.xml or .net.xml.gz. Throws std::runtime_error whose message names the file and
// what is wrong (missing, unreadable, not XML, not a SUMO network, no edges).
RoadNetwork loadRoadNetwork(const std::string& path);

}  // namespace standoff::sumo_net
