#include "tracking/turn_prior.h"

#include <algorithm>
#include <cmath>

#include "tracking/angles.h"

namespace standoff::tracking {
namespace {

double headingOf(const Eigen::Vector2d& t) { return std::atan2(t.y(), t.x()); }

}  // namespace

double turnAngle(const RoadMap& map, int from, int next) {
  const double heading = headingOf(map.pointAt(from, map.lane(from).length_m).tangent);
  const JunctionPath path = junctionPath(map, next);
  if (path.exit >= 0) return wrapAngle(headingOf(map.pointAt(path.exit, 0).tangent) - heading);
  const int last = path.last;
  return wrapAngle(headingOf(map.pointAt(last, map.lane(last).length_m).tangent) - heading);
}

int straightestSuccessor(const RoadMap& map, int lane, int max) {
  const RoadLane& from = map.lane(lane);
  const int n = std::min<int>(max, static_cast<int>(from.successors.size()));
  int best = -1;
  double best_turn = 1e9;
  for (int i = 0; i < n; ++i) {
    const double turn = std::abs(turnAngle(map, lane, from.successors[i]));
    if (turn < best_turn) best = from.successors[i], best_turn = turn;
  }
  return best;
}

int turnPrior(const RoadMap& map, int lane, double turn_sigma_rad, int max, int* next,
              double* weight, int from_road) {
  const RoadLane& from = map.lane(lane);
  const std::vector<double>* shares = from.turn_share.empty() ? nullptr : &from.turn_share;
  if (from_road >= 0)
    for (const RoadLane::TurnShareFrom& f : from.turn_share_from)
      if (f.from_road == from_road) shares = &f.share;
  if (!shares) return headingTurnPrior(map, lane, turn_sigma_rad, max, next, weight);
  const int n = std::min<int>(max, static_cast<int>(from.successors.size()));
  double total = 0;
  for (int i = 0; i < n; ++i) {
    next[i] = from.successors[i];
    weight[i] = (*shares)[i];
    total += weight[i];
  }
  for (int i = 0; i < n; ++i) weight[i] = total > 0 ? weight[i] / total : 1.0 / n;
  return n;
}

int headingTurnPrior(const RoadMap& map, int lane, double turn_sigma_rad, int max, int* next,
                     double* weight) {
  const RoadLane& from = map.lane(lane);
  const int n = std::min<int>(max, static_cast<int>(from.successors.size()));
  double total = 0;
  for (int i = 0; i < n; ++i) {
    next[i] = from.successors[i];
    const double turn = turnAngle(map, lane, next[i]);
    weight[i] = std::exp(-0.5 * turn * turn / (turn_sigma_rad * turn_sigma_rad));
    total += weight[i];
  }
  for (int i = 0; i < n; ++i) weight[i] = total > 0 ? weight[i] / total : 1.0 / n;
  return n;
}

}  // namespace standoff::tracking
