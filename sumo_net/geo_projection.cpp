#include "sumo_net/geo_projection.h"

#include <proj.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace standoff::sumo_net {

// One PROJ context per projection: PROJ objects must not be shared between threads, and a
// context keeps its own error state.
struct GeoProjection::Proj {
  PJ_CONTEXT* context = nullptr;
  PJ* pj = nullptr;
  bool radians = true;  // whether the inverse gives radians (PROJ definitions do)
  ~Proj() {
    if (pj) proj_destroy(pj);
    if (context) proj_context_destroy(context);
  }
};

GeoProjection::GeoProjection(const std::string& proj_parameter, const Eigen::Vector2d& net_offset)
    : proj_(std::make_unique<Proj>()), net_offset_(net_offset) {
  proj_->context = proj_context_create();
  if (!proj_->context) throw std::invalid_argument("PROJ cannot create a context");
  // No proj.db look-ups or network grids: a PROJ definition is self-contained, and nothing may
  // be downloaded at run time.
  proj_context_set_enable_network(proj_->context, 0);
  proj_log_level(proj_->context, PJ_LOG_NONE);
  proj_->pj = proj_create(proj_->context, proj_parameter.c_str());
  if (!proj_->pj) {
    const int code = proj_context_errno(proj_->context);
    throw std::invalid_argument("projParameter \"" + proj_parameter +
                                "\" is not a projection PROJ knows (" +
                                proj_context_errno_string(proj_->context, code) + ")");
  }
  if (!proj_pj_info(proj_->pj).has_inverse)
    throw std::invalid_argument("projParameter \"" + proj_parameter +
                                "\" has no inverse: no longitude and latitude from it");
  proj_->radians = proj_angular_output(proj_->pj, PJ_INV) != 0;
}

GeoProjection::~GeoProjection() = default;
GeoProjection::GeoProjection(GeoProjection&&) noexcept = default;
GeoProjection& GeoProjection::operator=(GeoProjection&&) noexcept = default;

Eigen::Vector2d GeoProjection::lonLat(const Eigen::Vector2d& net_xy) const {
  const Eigen::Vector2d projected = net_xy - net_offset_;
  PJ_COORD c = proj_coord(projected.x(), projected.y(), 0, 0);
  c = proj_trans(proj_->pj, PJ_INV, c);
  if (c.v[0] == HUGE_VAL || !std::isfinite(c.lp.lam) || !std::isfinite(c.lp.phi)) {
    proj_errno_reset(proj_->pj);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  const double to_degrees = proj_->radians ? 180.0 / M_PI : 1.0;
  return {c.lp.lam * to_degrees, c.lp.phi * to_degrees};
}

std::unique_ptr<GeoProjection> networkProjection(const RoadNetwork& network) {
  if (!network.location.geoReferenced()) return nullptr;
  try {
    return std::make_unique<GeoProjection>(network.location.proj_parameter,
                                           network.location.net_offset);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("road network '" + network.path + "': " + e.what());
  }
}

}  // namespace standoff::sumo_net
