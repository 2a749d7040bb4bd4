#pragma once
// DIR/tracks.geojson: the chase on a geo-referenced network as a GeoJSON FeatureCollection
// (RFC 7946: WGS84 longitude, latitude in degrees) that QGIS and web maps open as it is. One
// LineString per UAV of every law, one per UAV for the fused target estimate it flew on, and
// one for the target's true track; each feature's properties name its role, law, slot and unit
// (the same ids as sumo/fcd.xml: "nmpc.uav0", the target's SUMO id) and its time span.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cosim/chase_loop.h"
#include "sumo_net/geo_projection.h"

namespace standoff::cosim {

class GeoTracksObserver : public ChaseObserver {
 public:
  // expected_steps reserves the tracks' room, so that onStep does not allocate.
  GeoTracksObserver(const sumo_net::GeoProjection& geo, std::string target_id, double Ts,
                    int expected_steps);
  void onStep(const ChaseStep& step) override;
  // The FeatureCollection. A track of one point is a Point (a LineString needs two); a track
  // with none (an estimate never formed) is left out.
  std::string geojson() const;

 private:
  struct GeoTrack {
    std::string role;  // uav | estimate | target
    std::string law;   // empty for the target
    int slot = -1;     // -1 for the target
    std::string unit;
    std::vector<Eigen::Vector2d> lon_lat;
    double t_start_s = 0, t_end_s = 0;
  };
  void add(GeoTrack& track, const Eigen::Vector2d& net_xy, double t);
  GeoTrack& track(const char* role, const char* law, int slot);

  const sumo_net::GeoProjection& geo_;
  std::string target_id_;
  double Ts_;
  int expected_steps_;
  std::vector<GeoTrack> tracks_;  // the target, then per law and slot: uav, estimate
};

}  // namespace standoff::cosim
