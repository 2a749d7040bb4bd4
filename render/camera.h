#pragma once
// World <-> pixel mapping of one panel, and the smoothed follow camera that chooses it.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace standoff::render {

// Pixel (u, v) of world point (x, y): u = (x - origin.x) / m_per_px, v = (origin.y - y) / m_per_px,
// with integer (u, v) at pixel centres (OpenCV's drawing convention). World y points up (north).
struct CameraView {
  Eigen::Vector2d origin{0, 0};  // world position of the centre of pixel (0, 0)
  double m_per_px = 1;
  cv::Size size{1280, 720};

  cv::Point2d toPixel(const Eigen::Vector2d& world) const {
    return {(world.x() - origin.x()) / m_per_px, (origin.y() - world.y()) / m_per_px};
  }
  Eigen::Vector2d toWorld(const cv::Point2d& pixel) const {
    return {origin.x() + pixel.x * m_per_px, origin.y() - pixel.y * m_per_px};
  }
  Eigen::Vector2d centre() const {
    return toWorld({(size.width - 1) * 0.5, (size.height - 1) * 0.5});
  }
  static CameraView centredOn(const Eigen::Vector2d& centre, double m_per_px, cv::Size size);
};

// Critically damped smoothing (no overshoot, no jitter) of a scalar towards a moving goal.
class CriticallyDamped {
 public:
  explicit CriticallyDamped(double smoothing_time_s) : smoothing_time_s_(smoothing_time_s) {}
  double update(double goal, double dt_s);
  void reset(double value) {
    value_ = value;
    rate_ = 0;
    initialised_ = true;
  }
  bool initialised() const { return initialised_; }
  double rate() const { return rate_; }

 private:
  double smoothing_time_s_;
  double value_ = 0;
  double rate_ = 0;
  bool initialised_ = false;
};

// Follows a set of points (the standoff circle, UAVs, target) with smoothed centre and zoom. The
// zoom goal moves only when the scene no longer fits or is far too small (hysteresis), so in steady
// tracking the scale is constant and the cached road background is copied, not rescaled.
class FollowCamera {
 public:
  FollowCamera(cv::Size viewport, double smoothing_time_s, double padding_px);
  // circle_centre/radius: must stay in view; points: further points to keep in view.
  CameraView update(const Eigen::Vector2d& circle_centre, double circle_radius_m,
                    const std::vector<Eigen::Vector2d>& points, double dt_video_s);
  bool zoomSettled() const;  // the zoom has (nearly) stopped changing

 private:
  cv::Size viewport_;
  double padding_px_;
  double zoom_goal_m_per_px_ = 0;
  CriticallyDamped centre_x_, centre_y_, log_scale_;
};

}  // namespace standoff::render
