#pragma once
// The road network rasterised once (per zoom level) and reused for every frame. A redraw of a
// city's lanes costs tens of milliseconds (see the video notes), copying a cached raster well
// under one: so the raster is rebuilt only when the camera leaves it or its scale has drifted.
#include <vector>

#include <opencv2/core.hpp>

#include "render/camera.h"
#include "sumo_net/road_network.h"

namespace standoff::render {

class RoadBackground {
 public:
  // `buildings`: footprints drawn under the roads (radar.occlusion's buildings; may be empty).
  explicit RoadBackground(const sumo_net::RoadNetwork& network,
                          const std::vector<std::vector<Eigen::Vector2d>>& buildings = {});

  // Writes the background for `wanted` into `out` (resized to wanted.size) and returns the view
  // actually drawn: `wanted` snapped to the raster's pixel grid (a fraction of a pixel off), so
  // overlays drawn with the returned view line up exactly with the roads.
  // `allow_sharpen`: when the zoom has settled a little away from the raster's scale, redraw at
  // the exact scale instead of resampling forever.
  CameraView render(const CameraView& wanted, cv::Mat& out, bool allow_sharpen);

  // Draws every road into `image` as seen by `view` (no caching): used for the raster and the
  // inset map.
  void draw(const CameraView& view, cv::Mat& image, bool casing) const;

  int rebuildCount() const { return rebuilds_; }

 private:
  struct LaneGeometry {
    std::vector<Eigen::Vector2d> points;
    Eigen::Vector2d lo, hi;  // bounding box
    double width_m;
    cv::Scalar colour;
    bool internal;
    int rank;  // drawing order: internal lanes, then slow to fast roads
  };
  struct JunctionGeometry {
    std::vector<Eigen::Vector2d> polygon;
    Eigen::Vector2d lo, hi;
  };
  void rebuild(const CameraView& wanted);

  std::vector<LaneGeometry> lanes_;
  std::vector<JunctionGeometry> junctions_;
  std::vector<JunctionGeometry> buildings_;  // the same shape: a polygon and its box
  cv::Mat raster_;
  CameraView raster_view_;
  bool valid_ = false;
  int rebuilds_ = 0;
};

}  // namespace standoff::render
