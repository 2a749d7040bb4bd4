#include "cosim/geo_tracks_observer.h"

#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "cosim/agent_config.h"

namespace standoff::cosim {
namespace {

// 1e-7 degrees is about a centimetre: finer digits only make the file larger.
double rounded(double degrees) { return std::round(degrees * 1e7) / 1e7; }

}  // namespace

GeoTracksObserver::GeoTracksObserver(const sumo_net::GeoProjection& geo, std::string target_id,
                                     double Ts, int expected_steps)
    : geo_(geo), target_id_(std::move(target_id)), Ts_(Ts), expected_steps_(expected_steps) {
  track("target", "", -1).unit = target_id_;
}

GeoTracksObserver::GeoTrack& GeoTracksObserver::track(const char* role, const char* law, int slot) {
  for (GeoTrack& t : tracks_)
    if (t.role == role && t.law == law && t.slot == slot) return t;
  GeoTrack t;
  t.role = role;
  t.law = law;
  t.slot = slot;
  if (slot >= 0) t.unit = t.law + ".uav" + std::to_string(slot);
  t.lon_lat.reserve(static_cast<size_t>(expected_steps_) + 1);
  tracks_.push_back(std::move(t));
  return tracks_.back();
}

void GeoTracksObserver::add(GeoTrack& track, const Eigen::Vector2d& net_xy, double t) {
  const Eigen::Vector2d lon_lat = geo_.lonLat(net_xy);
  if (!lon_lat.allFinite()) return;
  if (track.lon_lat.empty()) track.t_start_s = t;
  track.t_end_s = t;
  track.lon_lat.push_back(lon_lat);
}

void GeoTracksObserver::onStep(const ChaseStep& step) {
  const double t = step.truth.t;
  add(tracks_.front(), step.truth.position, t);
  // Tracks are found by a scan of a handful of names (no strings are built); they exist from
  // the first step on, so nothing is allocated after it.
  for (const LawStep& law : step.laws) {
    const char* name = law.team.name().c_str();
    for (size_t i = 0; i < law.samples.size(); ++i) {
      const UavSample& sample = law.samples[i];
      const int slot = static_cast<int>(i);
      GeoTrack& uav = track("uav", name, slot);
      GeoTrack& estimate = track("estimate", name, slot);
      if (sample.lost) continue;
      add(uav, sample.position, t);
      if (sample.has_estimate) add(estimate, sample.fused_estimate, t);
    }
  }
}

std::string GeoTracksObserver::geojson() const {
  using nlohmann::json;
  json features = json::array();
  for (const GeoTrack& t : tracks_) {
    if (t.lon_lat.empty()) continue;
    json coordinates = json::array();
    for (const Eigen::Vector2d& p : t.lon_lat)
      coordinates.push_back({rounded(p.x()), rounded(p.y())});
    const bool point = t.lon_lat.size() == 1;
    json properties = {{"role", t.role},
                       {"law", t.law.empty() ? json(nullptr) : json(t.law)},
                       {"slot", t.slot < 0 ? json(nullptr) : json(t.slot)},
                       {"unit", t.unit},
                       {"t_start_s", t.t_start_s},
                       {"t_end_s", t.t_end_s},
                       {"step_s", Ts_}};
    features.push_back({{"type", "Feature"},
                        {"properties", properties},
                        {"geometry",
                         {{"type", point ? "Point" : "LineString"},
                          {"coordinates", point ? coordinates.front() : coordinates}}}});
  }
  const json collection = {{"type", "FeatureCollection"}, {"features", features}};
  return collection.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace standoff::cosim
