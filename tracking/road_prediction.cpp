#include "tracking/road_prediction.h"

#include <algorithm>
#include <cmath>

#include "tracking/angles.h"

namespace standoff::tracking {
namespace {

double headingOf(const Eigen::Vector2d& t) { return std::atan2(t.y(), t.x()); }

}  // namespace

int likelySuccessor(const RoadMap& map, const RoadHypotheses& hypotheses, int lane) {
  const RoadLane& from = map.lane(lane);
  if (from.successors.empty()) return -1;
  int best = -1;
  double best_weight = 0;
  for (int next : from.successors) {
    double w = 0;
    for (int i = 0; i < hypotheses.size(); ++i)
      if (hypotheses[i].lane == next) w += hypotheses[i].weight;
    if (w > best_weight) best = next, best_weight = w;
  }
  if (best >= 0) return best;
  const double heading = headingOf(map.pointAt(lane, from.length_m).tangent);
  double best_turn = 1e9;
  for (int next : from.successors) {
    const double turn = std::abs(
        wrapAngle(headingOf(map.pointAt(next, map.lane(next).length_m).tangent) - heading));
    if (turn < best_turn) best = next, best_turn = turn;
  }
  return best;
}

void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadPredictionStart& start, const RoadPredictionOptions& options,
                      Eigen::Ref<Eigen::Matrix2Xd> positions) {
  int lane = start.lane;
  double s = start.s, v = start.stopped ? 0.0 : std::max(0.0, start.v);
  double a = start.stopped ? 0.0 : start.a;
  const double decay = std::exp(-options.alpha * options.Ts);
  const double offset_decay = std::exp(-options.Ts / options.offset_decay_s);
  Eigen::Vector2d offset = start.offset;
  for (Eigen::Index k = 0; k < positions.cols(); ++k) {
    if (k > 0) {
      const double cap = options.speed_limit_factor * map.lane(lane).speed_limit_mps;
      v = std::max(0.0, v + a * options.Ts);
      // Over the limit (entering a slower lane or a turn): the driver brakes towards it.
      if (v > cap) v = cap + 0.5 * (v - cap), a = std::min(a, 0.0);
      a *= decay;
      s += v * options.Ts;
      offset *= offset_decay;
      while (s > map.lane(lane).length_m) {
        const int next = likelySuccessor(map, hypotheses, lane);
        if (next < 0) break;  // dead end: pointAt extends the last segment
        s -= map.lane(lane).length_m;
        lane = next;
      }
    }
    positions.col(k) = map.pointAt(lane, s).position + offset;
  }
}

}  // namespace standoff::tracking
