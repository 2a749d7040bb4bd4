#include "tracking/line_of_sight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace standoff::tracking {
namespace {

// Whether point p lies inside the polygon (even-odd rule).
bool inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool in = false;
  const size_t n = polygon.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

// The parameter s in [0, 1] along p + s d where it crosses segment a-b, or a negative value.
double crossing(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Eigen::Vector2d& a,
                const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double denominator = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denominator) < 1e-12) return -1.0;  // parallel: a grazing line is not blocked
  const Eigen::Vector2d w = a - p;
  const double s = (w.x() * e.y() - w.y() * e.x()) / denominator;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denominator;
  if (s < 0.0 || s > 1.0 || u < 0.0 || u > 1.0) return -1.0;
  return s;
}

}  // namespace

std::string validateBuilding(const Building& b) {
  if (b.footprint.size() < 3) return "a footprint needs at least 3 points";
  for (const Eigen::Vector2d& p : b.footprint)
    if (!p.allFinite()) return "a footprint point is not a finite number";
  if (!(b.height_m > 0.0) || !std::isfinite(b.height_m)) return "the height must be > 0";
  return {};
}

BuildingMap::BuildingMap(std::vector<Building> buildings, double cell_m)
    : buildings_(std::move(buildings)), cell_m_(cell_m), seen_(buildings_.size(), -1) {
  if (buildings_.empty()) return;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  boxes_.reserve(buildings_.size());
  for (const Building& b : buildings_) {
    Eigen::Vector4d box(b.footprint[0].x(), b.footprint[0].y(), b.footprint[0].x(),
                        b.footprint[0].y());
    for (const Eigen::Vector2d& p : b.footprint) {
      box(0) = std::min(box(0), p.x());
      box(1) = std::min(box(1), p.y());
      box(2) = std::max(box(2), p.x());
      box(3) = std::max(box(3), p.y());
    }
    boxes_.push_back(box);
    lo = lo.cwiseMin(box.head<2>());
    hi = hi.cwiseMax(box.tail<2>());
  }
  origin_ = lo;
  columns_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m_)) + 1);
  rows_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m_)) + 1);
  cells_.assign(static_cast<size_t>(columns_) * rows_, {});
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    const Eigen::Vector4d& box = boxes_[i];
    const int c0 = static_cast<int>((box(0) - origin_.x()) / cell_m_);
    const int c1 = static_cast<int>((box(2) - origin_.x()) / cell_m_);
    const int r0 = static_cast<int>((box(1) - origin_.y()) / cell_m_);
    const int r1 = static_cast<int>((box(3) - origin_.y()) / cell_m_);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) cells_[static_cast<size_t>(r) * columns_ + c].push_back(i);
  }
}

bool BuildingMap::blockedBy(const Building& b, const Eigen::Vector2d& from, double from_height,
                            const Eigen::Vector2d& to, double to_height) const {
  // Along p(s) = to + s (from - to), s = 0 at the car: the line climbs towards the aircraft, so
  // inside the footprint it is lowest at its car-side end: the car itself when the car stands
  // inside (a map error, or a car in a covered car park), else the first crossing.
  const Eigen::Vector2d d = from - to;
  double first = std::numeric_limits<double>::infinity();
  if (inside(b.footprint, to)) {
    first = 0.0;
  } else {
    const size_t n = b.footprint.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
      const double s = crossing(to, d, b.footprint[j], b.footprint[i]);
      if (s >= 0.0) first = std::min(first, s);
    }
  }
  if (!std::isfinite(first)) return false;
  const double height = to_height + first * (from_height - to_height);
  return height < b.height_m;
}

bool BuildingMap::blocks(const Eigen::Vector2d& from, double from_height, const Eigen::Vector2d& to,
                         double to_height) const {
  if (buildings_.empty()) return false;
  ++stamp_;
  const Eigen::Vector2d lo = from.cwiseMin(to), hi = from.cwiseMax(to);
  const int c0 = std::max(0, static_cast<int>(std::floor((lo.x() - origin_.x()) / cell_m_)));
  const int c1 =
      std::min(columns_ - 1, static_cast<int>(std::floor((hi.x() - origin_.x()) / cell_m_)));
  const int r0 = std::max(0, static_cast<int>(std::floor((lo.y() - origin_.y()) / cell_m_)));
  const int r1 =
      std::min(rows_ - 1, static_cast<int>(std::floor((hi.y() - origin_.y()) / cell_m_)));
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      for (int i : cells_[static_cast<size_t>(r) * columns_ + c]) {
        if (seen_[i] == stamp_) continue;
        seen_[i] = stamp_;
        const Eigen::Vector4d& box = boxes_[i];
        if (box(2) < lo.x() || box(0) > hi.x() || box(3) < lo.y() || box(1) > hi.y()) continue;
        if (blockedBy(buildings_[i], from, from_height, to, to_height)) return true;
      }
    }
  }
  return false;
}

}  // namespace standoff::tracking
