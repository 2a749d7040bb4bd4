#pragma once
// Draws one panel of the chase (roads, target, UAVs, estimate, HUD) with OpenCV, headless.
#include <array>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "render/camera.h"
#include "render/overlay_draw.h"
#include "render/panel_scene.h"
#include "render/render_options.h"
#include "render/road_background.h"
#include "sumo_net/road_network.h"

namespace standoff::render {

struct PanelLayout {
  cv::Size panel;   // whole panel
  int hud_height;   // HUD strip at the top; the map viewport is below it and never under it
  double ui_scale;  // 1 at 720 px panel height
  cv::Rect viewport() const { return {0, hud_height, panel.width, panel.height - hud_height}; }
  static PanelLayout forPanel(cv::Size panel);
};

class ChaseRenderer {
 public:
  ChaseRenderer(const sumo_net::RoadNetwork& network, cv::Size panel, CameraMode camera,
                double camera_smoothing_s, bool show_inset,
                const std::vector<std::vector<Eigen::Vector2d>>& buildings = {});

  // Draws `scene` into `panel` (allocated to the panel size unless it already has it and is
  // CV_8UC3: a view into a larger frame is drawn in place). dt_video_s advances the camera's
  // smoothing (1 / fps).
  void render(const PanelScene& scene, double dt_video_s, cv::Mat& panel);

  // World -> panel pixel mapping used by the last render (viewport offset included).
  cv::Point2d panelPixel(const Eigen::Vector2d& world) const;
  const CameraView& lastView() const { return view_; }
  const PanelLayout& layout() const { return layout_; }
  const RoadBackground& background() const { return background_; }

 private:
  CameraView chooseView(const PanelScene& scene, double dt_video_s);
  void drawScene(const PanelScene& scene, cv::Mat& viewport);
  void drawHud(const PanelScene& scene, cv::Mat& panel);
  void drawScaleBar(cv::Mat& viewport);
  void drawNorthArrow(cv::Mat& viewport);
  // What the marks mean (top left of the map), and the caption line (bottom centre).
  void drawLegend(cv::Mat& viewport);
  void drawCaption(const PanelScene& scene, cv::Mat& viewport);

  PanelLayout layout_;
  CameraMode mode_;
  bool show_inset_;
  RoadBackground background_;
  bool has_buildings_ = false;  // radar.occlusion: the legend explains the buildings
  FollowCamera follow_;
  CameraView whole_network_view_;
  CameraView view_;
  cv::Mat inset_;  // the whole network, drawn once
  CameraView inset_view_;
  std::array<double, 4> boundary_;
  // One stamp per place a string is drawn: each string is rasterised only when it changes.
  std::vector<TextStamp> uav_labels_, hud_errors_;  // by position in PanelScene::uavs
  TextStamp scale_label_, north_label_, hud_title_, hud_time_, hud_speed_, hud_phase_;
  TextStamp caption_label_, ellipse_scale_label_;
  std::array<TextStamp, 7> legend_labels_;
  std::vector<cv::Point2d> trail_px_;  // per-frame scratch, kept to avoid reallocation
  std::vector<cv::Scalar> trail_colours_;
};

}  // namespace standoff::render
