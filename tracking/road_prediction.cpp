#include "tracking/road_prediction.h"

#include <algorithm>
#include <cmath>

#include "tracking/turn_prior.h"

namespace standoff::tracking {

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
  double best_turn = 1e9;
  for (int next : from.successors) {
    const double turn = std::abs(turnAngle(map, lane, next));
    if (turn < best_turn) best = next, best_turn = turn;
  }
  return best;
}

int successorWeights(const RoadMap& map, const RoadHypotheses& hypotheses, int lane,
                     double turn_sigma_rad, int max, int* next, double* weight) {
  const RoadLane& from = map.lane(lane);
  const int n = std::min<int>(max, static_cast<int>(from.successors.size()));
  double evidence = 0;
  for (int i = 0; i < n; ++i) {
    next[i] = from.successors[i];
    weight[i] = 0;
    for (int h = 0; h < hypotheses.size(); ++h)
      if (hypotheses[h].lane == next[i]) weight[i] += hypotheses[h].weight;
    evidence += weight[i];
  }
  // No hypothesis past the split yet: the turn prior.
  if (!(evidence > 0)) return turnPrior(map, lane, turn_sigma_rad, max, next, weight);
  double total = 0;
  for (int i = 0; i < n; ++i) total += weight[i];
  for (int i = 0; i < n; ++i) weight[i] = total > 0 ? weight[i] / total : 1.0 / n;
  return n;
}

namespace {

constexpr int kMaxBranches = 12;

struct Branch {
  int lane;
  double s, v, a, weight;
};

}  // namespace

void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadPredictionStart& start, const RoadPredictionOptions& options,
                      Eigen::Ref<Eigen::Matrix2Xd> positions) {
  Branch branches[kMaxBranches];
  int count = 1;
  branches[0] = {start.lane, start.s, start.stopped ? 0.0 : std::max(0.0, start.v),
                 start.stopped ? 0.0 : start.a, 1.0};
  const double decay = std::exp(-options.alpha * options.Ts);
  const double offset_decay = std::exp(-options.Ts / options.offset_decay_s);
  Eigen::Vector2d offset = start.offset;
  for (Eigen::Index k = 0; k < positions.cols(); ++k) {
    if (k > 0) {
      offset *= offset_decay;
      for (int b = 0; b < count; ++b) {
        Branch& br = branches[b];
        const double cap = options.speed_limit_factor * map.lane(br.lane).speed_limit_mps;
        br.v = std::max(0.0, br.v + br.a * options.Ts);
        // Over the limit (entering a slower lane or a turn): the driver brakes towards it.
        if (br.v > cap) br.v = cap + 0.5 * (br.v - cap), br.a = std::min(br.a, 0.0);
        br.a *= decay;
        br.s += br.v * options.Ts;
      }
      // Lane ends, for the branches spawned here too (count grows inside the loop).
      for (int b = 0; b < count; ++b) {
        Branch& br = branches[b];
        while (br.s > map.lane(br.lane).length_m) {
          int next[kMaxTurnSuccessors];
          double weight[kMaxTurnSuccessors];
          const int n = successorWeights(map, hypotheses, br.lane, options.turn_sigma_rad,
                                         kMaxTurnSuccessors, next, weight);
          if (n == 0) break;  // dead end: pointAt extends the last segment
          br.s -= map.lane(br.lane).length_m;
          int best = 0;
          for (int i = 1; i < n; ++i)
            if (weight[i] > weight[best]) best = i;
          // The most likely branch continues this one; with the mixture on, the others become
          // branches of their own while there is room (without room their weight stays here).
          double spawned = 0;
          for (int i = 0; i < n && options.branch_mixture; ++i) {
            if (i == best || count >= kMaxBranches) continue;
            branches[count++] = {next[i], br.s, br.v, br.a, br.weight * weight[i]};
            spawned += weight[i];
          }
          br.weight *= 1.0 - spawned;
          br.lane = next[best];
        }
      }
    }
    Eigen::Vector2d sum(0, 0);
    double total = 0;
    for (int b = 0; b < count; ++b) {
      sum += branches[b].weight * map.pointAt(branches[b].lane, branches[b].s).position;
      total += branches[b].weight;
    }
    positions.col(k) = sum / total + offset;
  }
}

}  // namespace standoff::tracking
