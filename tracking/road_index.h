#pragma once
// A uniform grid over line segments: each cell lists the segments whose bounding box touches
// it, stored flat (offsets + entries) so that a query walks contiguous memory and allocates
// nothing. A segment appears in several cells; callers that need each segment once dedupe.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace standoff::tracking {

struct SegmentRef {
  std::int32_t lane;
  std::int32_t segment;  // from points[segment] to points[segment + 1]
};

class RoadIndex {
 public:
  struct Segment {
    Eigen::Vector2d a, b;
    SegmentRef ref;
  };

  RoadIndex() = default;
  // cell_size_m <= 0 chooses one from the segments' mean length, bounded so that the grid
  // stays below a few million cells on city-sized networks.
  RoadIndex(const std::vector<Segment>& segments, double cell_size_m);

  double cellSize() const { return cell_; }
  std::size_t cellCount() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }

  // True when p lies inside the grid; then ringNear() may be used.
  bool inside(const Eigen::Vector2d& p) const {
    return !offsets_.empty() && p.x() >= origin_.x() && p.y() >= origin_.y() &&
           p.x() < origin_.x() + nx_ * cell_ && p.y() < origin_.y() + ny_ * cell_;
  }

  // Calls visit(SegmentRef) for every entry of the cells at Chebyshev distance `ring` from the
  // cell holding p (ring 0 is that cell). Every point of a cell at ring k + 1 or beyond is at
  // least k cells away from p, which bounds an expanding nearest search.
  template <typename Visit>
  void ringNear(const Eigen::Vector2d& p, int ring, Visit&& visit) const {
    const int cx = clampX(std::floor((p.x() - origin_.x()) / cell_));
    const int cy = clampY(std::floor((p.y() - origin_.y()) / cell_));
    for (int y = cy - ring; y <= cy + ring; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = y == cy - ring || y == cy + ring;
      for (int x = cx - ring; x <= cx + ring; x += edge_row || ring == 0 ? 1 : 2 * ring) {
        if (x < 0 || x >= nx_) continue;
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        for (std::uint32_t i = offsets_[c]; i < offsets_[c + 1]; ++i) visit(entries_[i]);
      }
    }
  }

  // Calls visit(SegmentRef) for every entry in the cells the square [p - r, p + r] touches.
  template <typename Visit>
  void forEachNear(const Eigen::Vector2d& p, double r, Visit&& visit) const {
    if (offsets_.empty() || !(r >= 0)) return;
    const int x0 = clampX(std::floor((p.x() - r - origin_.x()) / cell_));
    const int x1 = clampX(std::floor((p.x() + r - origin_.x()) / cell_));
    const int y0 = clampY(std::floor((p.y() - r - origin_.y()) / cell_));
    const int y1 = clampY(std::floor((p.y() + r - origin_.y()) / cell_));
    if (p.x() + r < origin_.x() || p.y() + r < origin_.y() ||
        p.x() - r > origin_.x() + nx_ * cell_ || p.y() - r > origin_.y() + ny_ * cell_)
      return;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        for (std::uint32_t i = offsets_[c]; i < offsets_[c + 1]; ++i) visit(entries_[i]);
      }
  }

 private:
  int clampX(double v) const { return v < 0 ? 0 : (v >= nx_ ? nx_ - 1 : static_cast<int>(v)); }
  int clampY(double v) const { return v < 0 ? 0 : (v >= ny_ ? ny_ - 1 : static_cast<int>(v)); }

  Eigen::Vector2d origin_{0, 0};
  double cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> offsets_;  // cell c's entries are [offsets_[c], offsets_[c + 1])
  std::vector<SegmentRef> entries_;
};

}  // namespace standoff::tracking
