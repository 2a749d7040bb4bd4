#include "tracking/road_index.h"

#include <algorithm>

namespace standoff::tracking {
namespace {

constexpr double kMaxCells = 4.0e6;

}  // namespace

RoadIndex::RoadIndex(const std::vector<Segment>& segments, double cell_size_m) {
  if (segments.empty()) return;
  Eigen::Vector2d lo = segments.front().a, hi = lo;
  double total_length = 0;
  for (const Segment& s : segments) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    total_length += (s.b - s.a).norm();
  }
  // About one mean segment per cell: long straight segments span a few cells, short curved
  // ones share one, and a query of a few tens of metres touches a handful of cells.
  double cell =
      cell_size_m > 0 ? cell_size_m : std::clamp(total_length / segments.size(), 5.0, 100.0);
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d(1, 1));
  while ((extent.x() / cell + 1) * (extent.y() / cell + 1) > kMaxCells) cell *= 1.5;
  cell_ = cell;
  origin_ = lo;
  nx_ = static_cast<int>(extent.x() / cell) + 1;
  ny_ = static_cast<int>(extent.y() / cell) + 1;

  offsets_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  auto cellsOf = [&](const Segment& s, auto&& each) {
    const Eigen::Vector2d a = s.a.cwiseMin(s.b) - origin_, b = s.a.cwiseMax(s.b) - origin_;
    const int x0 = clampX(std::floor(a.x() / cell_)), x1 = clampX(std::floor(b.x() / cell_));
    const int y0 = clampY(std::floor(a.y() / cell_)), y1 = clampY(std::floor(b.y() / cell_));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) each(static_cast<std::size_t>(y) * nx_ + x);
  };
  for (const Segment& s : segments) cellsOf(s, [&](std::size_t c) { ++offsets_[c + 1]; });
  for (std::size_t c = 1; c < offsets_.size(); ++c) offsets_[c] += offsets_[c - 1];
  entries_.resize(offsets_.back());
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Segment& s : segments) cellsOf(s, [&](std::size_t c) { entries_[fill[c]++] = s.ref; });
}

}  // namespace standoff::tracking
