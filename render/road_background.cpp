#include "render/road_background.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "render/road_style.h"

namespace standoff::render {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for cv drawing: smoother anti-aliased roads
constexpr double kOne = 1 << kShift;

cv::Point fixedPoint(const CameraView& view, const Eigen::Vector2d& world) {
  const cv::Point2d p = view.toPixel(world);
  return {static_cast<int>(std::lround(p.x * kOne)), static_cast<int>(std::lround(p.y * kOne))};
}

bool overlaps(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& view_lo,
              const Eigen::Vector2d& view_hi) {
  return lo.x() <= view_hi.x() && hi.x() >= view_lo.x() && lo.y() <= view_hi.y() &&
         hi.y() >= view_lo.y();
}

// How far the raster extends beyond the viewport, so that following the target re-uses it for a
// while before a rebuild.
constexpr double kRasterMargin = 1.6;
// Resampling the raster stays acceptable (sharpness) within this scale ratio.
constexpr double kMaxResample = 1.15;
constexpr double kSameScale = 1e-3;

}  // namespace

RoadBackground::RoadBackground(const sumo_net::RoadNetwork& network,
                               const std::vector<std::vector<Eigen::Vector2d>>& buildings) {
  for (const auto& footprint : buildings) {
    if (footprint.size() < 3) continue;
    JunctionGeometry g{footprint, footprint.front(), footprint.front()};
    for (const auto& p : footprint) {
      g.lo = g.lo.cwiseMin(p);
      g.hi = g.hi.cwiseMax(p);
    }
    buildings_.push_back(std::move(g));
  }
  for (const auto& edge : network.edges) {
    for (const auto& lane : edge.lanes) {
      if (lane.shape.size() < 2) continue;
      LaneGeometry g;
      g.points = lane.shape;
      g.lo = g.hi = lane.shape.front();
      for (const auto& p : lane.shape) {
        g.lo = g.lo.cwiseMin(p);
        g.hi = g.hi.cwiseMax(p);
      }
      g.width_m = lane.width_m;
      g.internal = edge.internal;
      g.colour = edge.internal ? style::kJunction : style::roadColour(lane.speed_mps);
      g.rank = edge.internal ? 0 : 1 + static_cast<int>(lane.speed_mps);
      const double pad = lane.width_m;
      g.lo.array() -= pad;
      g.hi.array() += pad;
      lanes_.push_back(std::move(g));
    }
  }
  // Slow roads first, fast ones on top: highways stay continuous where they cross streets.
  std::stable_sort(lanes_.begin(), lanes_.end(),
                   [](const LaneGeometry& a, const LaneGeometry& b) { return a.rank < b.rank; });
  for (const auto& junction : network.junctions) {
    if (junction.shape.size() < 3) continue;
    JunctionGeometry g;
    g.polygon = junction.shape;
    g.lo = g.hi = junction.shape.front();
    for (const auto& p : junction.shape) {
      g.lo = g.lo.cwiseMin(p);
      g.hi = g.hi.cwiseMax(p);
    }
    junctions_.push_back(std::move(g));
  }
}

void RoadBackground::draw(const CameraView& view, cv::Mat& image, bool casing) const {
  image.create(view.size, CV_8UC3);
  image.setTo(style::kGround);
  const double margin = 2 * view.m_per_px;
  const Eigen::Vector2d view_lo =
      view.toWorld({-1.0, static_cast<double>(view.size.height)}).array() - margin;
  const Eigen::Vector2d view_hi =
      view.toWorld({static_cast<double>(view.size.width), -1.0}).array() + margin;

  std::vector<cv::Point> points;
  auto lanePoints = [&](const LaneGeometry& lane) {
    points.clear();
    for (const auto& p : lane.points) points.push_back(fixedPoint(view, p));
  };
  auto thickness = [&](const LaneGeometry& lane, int extra) {
    return std::max(1, static_cast<int>(std::lround(lane.width_m / view.m_per_px)) + extra);
  };
  for (const auto& building : buildings_) {
    if (!overlaps(building.lo, building.hi, view_lo, view_hi)) continue;
    points.clear();
    for (const auto& p : building.polygon) points.push_back(fixedPoint(view, p));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, style::kBuilding, cv::LINE_AA,
                 kShift);
  }
  if (casing) {  // a dark outline under every road keeps adjacent roads apart
    for (const auto& lane : lanes_) {
      if (lane.internal || !overlaps(lane.lo, lane.hi, view_lo, view_hi)) continue;
      lanePoints(lane);
      cv::polylines(image, points, false, style::kCasing, thickness(lane, 2), cv::LINE_AA, kShift);
    }
  }
  for (const auto& junction : junctions_) {
    if (!overlaps(junction.lo, junction.hi, view_lo, view_hi)) continue;
    points.clear();
    for (const auto& p : junction.polygon) points.push_back(fixedPoint(view, p));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, style::kJunction, cv::LINE_AA,
                 kShift);
  }
  for (const auto& lane : lanes_) {
    if (!overlaps(lane.lo, lane.hi, view_lo, view_hi)) continue;
    lanePoints(lane);
    cv::polylines(image, points, false, lane.colour, thickness(lane, 0), cv::LINE_AA, kShift);
  }
}

void RoadBackground::rebuild(const CameraView& wanted) {
  const cv::Size size(static_cast<int>(std::ceil(wanted.size.width * kRasterMargin)),
                      static_cast<int>(std::ceil(wanted.size.height * kRasterMargin)));
  raster_view_ = CameraView::centredOn(wanted.centre(), wanted.m_per_px, size);
  draw(raster_view_, raster_, true);
  valid_ = true;
  ++rebuilds_;
}

CameraView RoadBackground::render(const CameraView& wanted, cv::Mat& out, bool allow_sharpen) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (valid_) {
      const double ratio = wanted.m_per_px / raster_view_.m_per_px;
      const bool same_scale = std::abs(ratio - 1) < kSameScale;
      const bool scale_ok =
          ratio < kMaxResample && ratio > 1 / kMaxResample && (same_scale || !allow_sharpen);
      if (scale_ok) {
        const int crop_w = same_scale ? wanted.size.width
                                      : static_cast<int>(std::lround(wanted.size.width * ratio));
        const int crop_h = same_scale ? wanted.size.height
                                      : static_cast<int>(std::lround(wanted.size.height * ratio));
        const double r = same_scale ? 1.0 : static_cast<double>(crop_w) / wanted.size.width;
        // Integer crop offset in raster pixels of the wanted view's pixel (0, 0) footprint.
        const cv::Point2d first = raster_view_.toPixel(wanted.origin);
        const int ox = static_cast<int>(std::lround(first.x + 0.5 * r - 0.5));
        const int oy = static_cast<int>(std::lround(first.y + 0.5 * r - 0.5));
        const cv::Rect crop(ox, oy, crop_w, crop_h);
        if ((crop & cv::Rect({0, 0}, raster_.size())) == crop) {
          CameraView actual;
          actual.size = wanted.size;
          actual.m_per_px = raster_view_.m_per_px * r;
          // Output pixel j samples raster coordinate o + (j + 0.5) r - 0.5 (cv::resize's mapping).
          actual.origin = raster_view_.toWorld({ox - 0.5 + 0.5 * r, oy - 0.5 + 0.5 * r});
          if (same_scale) {
            raster_(crop).copyTo(out);
          } else {
            cv::resize(raster_(crop), out, wanted.size, 0, 0, cv::INTER_LINEAR);
          }
          return actual;
        }
      }
    }
    rebuild(wanted);
  }
  // Unreachable: a fresh raster always contains the wanted view at the same scale.
  draw(wanted, out, true);
  return wanted;
}

}  // namespace standoff::render
