#pragma once
// SUMO network coordinates to WGS84 longitude and latitude, the way SUMO's GeoConvHelper and
// sumolib's convertXY2LonLat compute them: take the network offset off, then invert the
// network's projection (its <location projParameter>) with PROJ. Only geo-referenced networks
// (OSM imports, netconvert with a projection) have one.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "sumo_net/road_network.h"

namespace standoff::sumo_net {

class GeoProjection {
 public:
  // Throws std::invalid_argument naming the definition when PROJ cannot invert it.
  GeoProjection(const std::string& proj_parameter, const Eigen::Vector2d& net_offset);
  ~GeoProjection();
  GeoProjection(GeoProjection&&) noexcept;
  GeoProjection& operator=(GeoProjection&&) noexcept;

  // Degrees: (longitude, latitude). NaN for a point the projection cannot invert.
  Eigen::Vector2d lonLat(const Eigen::Vector2d& net_xy) const;

 private:
  struct Proj;
  std::unique_ptr<Proj> proj_;
  Eigen::Vector2d net_offset_;
};

// The network's projection, or null when it is not geo-referenced. Throws std::invalid_argument
// ("road network 'path': projParameter ... : why") when it claims one that PROJ cannot use.
std::unique_ptr<GeoProjection> networkProjection(const RoadNetwork& network);

}  // namespace standoff::sumo_net
