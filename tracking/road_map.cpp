#include "tracking/road_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace standoff::tracking {
namespace {

void fail(const RoadLane& lane, const std::string& problem) {
  throw std::invalid_argument("road map lane '" + lane.id + "': " + problem);
}

void checkShares(const RoadLane& lane, const std::vector<double>& shares) {
  if (shares.size() != lane.successors.size()) fail(lane, "turn shares must be one per successor");
  double total = 0;
  for (double share : shares) {
    if (!std::isfinite(share) || share < 0) fail(lane, "turn shares must be finite and >= 0");
    total += share;
  }
  if (std::abs(total - 1.0) > 1e-6) fail(lane, "turn shares must sum to 1");
}

// The shares `lane` is to carry (RoadLane::turn_share, turn_share_from).
void checkTurnShares(const RoadLane& lane, const std::vector<double>& share,
                     const std::vector<RoadLane::TurnShareFrom>& share_from) {
  if (!share.empty()) checkShares(lane, share);
  for (const RoadLane::TurnShareFrom& from : share_from) {
    if (from.from_road < 0) fail(lane, "turn shares from a road need the road (>= 0)");
    checkShares(lane, from.share);
  }
}

// Junction paths are a few internal lanes long; the bound only guards against a cycle of
// internal lanes in a malformed map.
constexpr int kMaxInternalChain = 16;

void prepare(RoadLane& lane, int lane_count, int junction_count) {
  if (!std::isfinite(lane.speed_limit_mps) || lane.speed_limit_mps <= 0)
    fail(lane, "speed limit must be finite and > 0");
  if (!std::isfinite(lane.width_m) || lane.width_m <= 0) fail(lane, "width must be finite and > 0");
  if (lane.end_junction < -1 || lane.end_junction >= junction_count)
    fail(lane, "end junction index out of range");
  for (int next : lane.successors)
    if (next < 0 || next >= lane_count) fail(lane, "successor index out of range");
  if (!lane.link_priority.empty() && lane.link_priority.size() != lane.successors.size())
    fail(lane, "link priorities must be one per successor");
  checkTurnShares(lane, lane.turn_share, lane.turn_share_from);
  std::vector<Eigen::Vector2d> points;
  points.reserve(lane.points.size());
  for (const Eigen::Vector2d& p : lane.points) {
    if (!p.allFinite()) fail(lane, "shape has a non-finite point");
    if (points.empty() || (p - points.back()).norm() > 1e-9) points.push_back(p);
  }
  if (points.size() < 2) fail(lane, "shape needs at least two distinct points");
  lane.points = std::move(points);
  lane.arc.assign(lane.points.size(), 0.0);
  for (std::size_t i = 1; i < lane.points.size(); ++i)
    lane.arc[i] = lane.arc[i - 1] + (lane.points[i] - lane.points[i - 1]).norm();
  lane.length_m = lane.arc.back();
}

std::vector<RoadIndex::Segment> segmentsOf(const std::vector<RoadLane>& lanes) {
  std::vector<RoadIndex::Segment> segments;
  for (std::size_t l = 0; l < lanes.size(); ++l)
    for (std::size_t i = 0; i + 1 < lanes[l].points.size(); ++i)
      segments.push_back({lanes[l].points[i],
                          lanes[l].points[i + 1],
                          {static_cast<std::int32_t>(l), static_cast<std::int32_t>(i)}});
  return segments;
}

}  // namespace

RoadMap::RoadMap(std::vector<RoadLane> lanes, std::vector<RoadJunction> junctions,
                 double cell_size_m)
    : lanes_(std::move(lanes)), junctions_(std::move(junctions)) {
  for (RoadLane& lane : lanes_) prepare(lane, laneCount(), static_cast<int>(junctions_.size()));
  for (RoadLane& lane : lanes_) lane.predecessors.clear();
  for (int i = 0; i < laneCount(); ++i)
    for (int next : lanes_[i].successors) lanes_[next].predecessors.push_back(i);
  index_ = RoadIndex(segmentsOf(lanes_), cell_size_m);
}

void RoadMap::setTurnShares(int lane, std::vector<double> share,
                            std::vector<RoadLane::TurnShareFrom> share_from) {
  checkTurnShares(lanes_[lane], share, share_from);
  lanes_[lane].turn_share = std::move(share);
  lanes_[lane].turn_share_from = std::move(share_from);
}

JunctionPath junctionPath(const RoadMap& map, int next) {
  JunctionPath path;
  int lane = next;
  for (int k = 0; k < kMaxInternalChain; ++k) {
    const RoadLane& l = map.lane(lane);
    if (!l.internal) {
      path.exit = path.last = lane;
      return path;
    }
    path.internal_s += l.length_m / l.speed_limit_mps;
    if (l.successors.size() != 1) break;
    lane = l.successors.front();
  }
  path.last = lane;
  return path;
}

int RoadMap::findLane(const std::string& id) const {
  for (int i = 0; i < laneCount(); ++i)
    if (lanes_[i].id == id) return i;
  return -1;
}

LanePose RoadMap::pointAt(int lane_index, double s) const {
  const RoadLane& lane = lanes_[lane_index];
  // The segment holding s; before the start and past the end the end segments extend.
  const auto it = std::upper_bound(lane.arc.begin() + 1, lane.arc.end() - 1, s);
  const std::size_t i = static_cast<std::size_t>(it - lane.arc.begin()) - 1;
  const Eigen::Vector2d d = lane.points[i + 1] - lane.points[i];
  const double length = lane.arc[i + 1] - lane.arc[i];
  LanePose pose;
  pose.tangent = d / length;
  pose.position = lane.points[i] + pose.tangent * (s - lane.arc[i]);
  return pose;
}

LaneMatch RoadMap::projectOnSegment(int lane_index, int segment, const Eigen::Vector2d& p) const {
  const RoadLane& lane = lanes_[lane_index];
  const Eigen::Vector2d a = lane.points[segment];
  const Eigen::Vector2d d = lane.points[segment + 1] - a;
  const double length = lane.arc[segment + 1] - lane.arc[segment];
  const Eigen::Vector2d t = d / length;
  const Eigen::Vector2d ap = p - a;
  const double along = std::clamp(ap.dot(t), 0.0, length);
  LaneMatch m;
  m.lane = lane_index;
  m.s = lane.arc[segment] + along;
  m.lateral = t.x() * ap.y() - t.y() * ap.x();
  m.distance = (ap - along * t).norm();
  return m;
}

LaneMatch RoadMap::project(int lane_index, const Eigen::Vector2d& p) const {
  LaneMatch best;
  best.distance = std::numeric_limits<double>::infinity();
  const int segments = static_cast<int>(lanes_[lane_index].points.size()) - 1;
  for (int i = 0; i < segments; ++i) {
    const LaneMatch m = projectOnSegment(lane_index, i, p);
    if (m.distance < best.distance) best = m;
  }
  return best;
}

LaneMatch RoadMap::nearest(const Eigen::Vector2d& p, double radius) const {
  LaneMatch best;
  best.lane = -1;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&](SegmentRef ref) {
    const LaneMatch m = projectOnSegment(ref.lane, ref.segment, p);
    if (m.distance <= radius && m.distance < best.distance) best = m;
  };
  if (!index_.inside(p) || !(radius >= 0)) {
    index_.forEachNear(p, radius, consider);
    return best;
  }
  // Rings outward from p's cell until nothing unvisited can be nearer (or beyond radius): a
  // query near a road stops after a ring or two whatever the radius.
  const double cell = index_.cellSize();
  for (int ring = 0;; ++ring) {
    index_.ringNear(p, ring, consider);
    const double unvisited = ring * cell;  // lower bound on the distance to ring + 1
    if (best.distance <= unvisited || unvisited > radius) break;
    if (ring > 0 && unvisited > cell * (index_.cellCount() + 1)) break;
  }
  return best;
}

int RoadMap::candidates(const Eigen::Vector2d& p, double radius, LaneMatch* out, int max) const {
  if (max <= 0) return 0;
  int count = 0;
  index_.forEachNear(p, radius, [&](SegmentRef ref) {
    const LaneMatch m = projectOnSegment(ref.lane, ref.segment, p);
    if (m.distance > radius) return;
    // Best per lane: a lane already listed keeps its nearer point. When the list is full the
    // farthest entry gives way; the list's worst only shrinks, so an evicted lane never
    // returns with a worse point than its best.
    int worst = 0;
    for (int i = 0; i < count; ++i) {
      if (out[i].lane == m.lane) {
        if (m.distance < out[i].distance) out[i] = m;
        return;
      }
      if (out[i].distance > out[worst].distance) worst = i;
    }
    if (count < max)
      out[count++] = m;
    else if (m.distance < out[worst].distance)
      out[worst] = m;
  });
  std::sort(out, out + count,
            [](const LaneMatch& a, const LaneMatch& b) { return a.distance < b.distance; });
  return count;
}

}  // namespace standoff::tracking
