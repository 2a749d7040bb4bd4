#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace standoff::render {

CameraView CameraView::centredOn(const Eigen::Vector2d& centre, double m_per_px, cv::Size size) {
  CameraView view;
  view.m_per_px = m_per_px;
  view.size = size;
  view.origin = {centre.x() - (size.width - 1) * 0.5 * m_per_px,
                 centre.y() + (size.height - 1) * 0.5 * m_per_px};
  return view;
}

double CriticallyDamped::update(double goal, double dt_s) {
  if (!initialised_) {
    reset(goal);
    return value_;
  }
  if (smoothing_time_s_ <= 0) {
    rate_ = 0;
    value_ = goal;
    return value_;
  }
  // Closed-form step of a critically damped spring (exact for constant goal over dt), as in
  // Game Programming Gems 4 "Critically Damped Ease-In/Ease-Out Smoothing": stable for any dt.
  const double omega = 2.0 / smoothing_time_s_;
  const double x = omega * dt_s;
  const double decay = 1.0 / (1.0 + x + 0.48 * x * x + 0.235 * x * x * x);
  const double change = value_ - goal;
  const double temp = (rate_ + omega * change) * dt_s;
  rate_ = (rate_ - omega * temp) * decay;
  value_ = goal + (change + temp) * decay;
  return value_;
}

FollowCamera::FollowCamera(cv::Size viewport, double smoothing_time_s, double padding_px)
    : viewport_(viewport),
      padding_px_(padding_px),
      centre_x_(smoothing_time_s),
      centre_y_(smoothing_time_s),
      log_scale_(smoothing_time_s) {}

CameraView FollowCamera::update(const Eigen::Vector2d& circle_centre, double circle_radius_m,
                                const std::vector<Eigen::Vector2d>& points, double dt_video_s) {
  Eigen::Vector2d lo = circle_centre.array() - circle_radius_m;
  Eigen::Vector2d hi = circle_centre.array() + circle_radius_m;
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d goal_centre = 0.5 * (lo + hi);
  const double cx = centre_x_.update(goal_centre.x(), dt_video_s);
  const double cy = centre_y_.update(goal_centre.y(), dt_video_s);

  // Zoom needed to fit everything around the SMOOTHED centre (so the lagging centre cannot push
  // anything out of view).
  const Eigen::Vector2d centre(cx, cy);
  const Eigen::Vector2d half = (hi - centre).cwiseMax(centre - lo);
  const double usable_w = std::max(8.0, viewport_.width * 0.5 - padding_px_);
  const double usable_h = std::max(8.0, viewport_.height * 0.5 - padding_px_);
  const double needed = std::max({half.x() / usable_w, half.y() / usable_h, 1e-3});
  if (zoom_goal_m_per_px_ <= 0 || needed > zoom_goal_m_per_px_ ||
      needed < 0.7 * zoom_goal_m_per_px_) {
    zoom_goal_m_per_px_ = needed * 1.12;  // headroom, so small changes do not move the zoom
  }
  const double m_per_px = std::exp(log_scale_.update(std::log(zoom_goal_m_per_px_), dt_video_s));
  return CameraView::centredOn(centre, m_per_px, viewport_);
}

bool FollowCamera::zoomSettled() const { return std::abs(log_scale_.rate()) < 2e-3; }

}  // namespace standoff::render
