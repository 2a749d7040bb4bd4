#include "tracking/road_hypotheses.h"

#include <algorithm>
#include <cmath>

namespace standoff::tracking {
namespace {

constexpr int kMaxSplitPasses = 4;  // lanes shorter than one step's travel, chained
// The stop-line child's speed and acceleration spreads (it is stopped: v = a = 0).
constexpr double kHeldSpeedVariance = 0.25;         // (0.5 m/s)^2
constexpr double kHeldAccelerationVariance = 0.25;  // (0.5 m/s^2)^2
constexpr double kBrakingMps2 = 0.5;
constexpr double kMovingSplitProbability = 0.05;

AlongEstimate mergeEstimates(double wa, const AlongEstimate& a, double wb, const AlongEstimate& b) {
  AlongEstimate out;
  const double total = wa + wb;
  if (total <= 0) return a;
  out.x = (wa * a.x + wb * b.x) / total;
  const AlongVector da = a.x - out.x, db = b.x - out.x;
  out.P = (wa * (a.P + da * da.transpose()) + wb * (b.P + db * db.transpose())) / total;
  return out;
}

// A hypothesis splits when its mixture passed the lane's end, or when a moving model of some
// weight did: a car pulling away from a stop line is held by its stopped model for a few returns,
// and its moving models would meanwhile drive on along the straight extension past the line
// instead of into the junction's lanes.
bool passedLaneEnd(const RoadHypothesis& h, const AlongEstimate& combined, double length_m) {
  if (combined.x(0) > length_m) return true;
  for (int m = 0; m < kRoadModels; ++m)
    if (m != kStopped && h.probability[m] > kMovingSplitProbability && h.model[m].x(0) > length_m)
      return true;
  return false;
}

// Probability that the along-road acceleration is below -kBrakingMps2: only a braking car stops
// at the line. One that pulls away from it, or cruises through, crosses with a >= 0; holding a
// share of those at the line would drag the track behind every car leaving a junction.
double brakingProbability(const AlongEstimate& e) {
  const double sigma = std::sqrt(std::max(e.P(2, 2), 1e-12));
  return 0.5 * std::erfc((e.x(2) + kBrakingMps2) / (sigma * std::sqrt(2.0)));
}

// combined: h's mixture (h.combined()).
RoadHypothesis heldAtLineEnd(const RoadHypothesis& h, const AlongEstimate& combined,
                             double length_m, double weight) {
  RoadHypothesis held = h;
  held.weight = weight;
  const double overshoot = combined.x(0) - length_m;
  for (int m = 0; m < kRoadModels; ++m) {
    held.model[m].x = AlongVector(length_m, 0, 0);
    held.model[m].P = AlongMatrix::Zero();
    // The car stopped somewhere before the line the estimate passed: as uncertain as the
    // estimate, and at least by the overshoot.
    held.model[m].P(0, 0) = combined.P(0, 0) + overshoot * overshoot;
    held.model[m].P(1, 1) = kHeldSpeedVariance;
    held.model[m].P(2, 2) = kHeldAccelerationVariance;
    held.probability[m] = m == kStopped ? 1.0 : 0.0;
  }
  return held;
}

// Raises h's free-flow probability to at least p, the other models keeping their ratios.
void favourFreeFlow(RoadHypothesis& h, double p) {
  const double free = h.probability[kFreeFlow];
  if (!(p > free)) return;
  const double rest = 1.0 - free;
  for (int m = 0; m < kRoadModels; ++m)
    h.probability[m] = m == kFreeFlow ? p
                       : rest > 0     ? h.probability[m] * (1.0 - p) / rest
                                      : (1.0 - p) / (kRoadModels - 1);
}

}  // namespace

bool RoadHypotheses::add(const RoadHypothesis& h) {
  if (count_ >= kCapacity) return false;
  items_[count_++] = h;
  return true;
}

void RoadHypotheses::splitAtLaneEnds(const RoadMap& map, double merge_distance_m,
                                     double stop_line_probability, double turn_sigma_rad,
                                     double exit_free_flow) {
  for (int pass = 0; pass < kMaxSplitPasses; ++pass) {
    int out = 0;
    bool split = false;
    for (int i = 0; i < count_; ++i) {
      const RoadHypothesis& h = items_[i];
      const RoadLane& lane = map.lane(h.lane);
      const AlongEstimate combined = h.combined();
      if (!passedLaneEnd(h, combined, lane.length_m) || lane.successors.empty()) {
        if (out < static_cast<int>(scratch_.size())) scratch_[out++] = h;
        continue;
      }
      split = true;
      double moving_weight = h.weight;
      if (stop_line_probability > 0 && !lane.internal && lane.end_junction >= 0 &&
          out < static_cast<int>(scratch_.size())) {
        const double held = h.weight * stop_line_probability * brakingProbability(combined);
        scratch_[out++] = heldAtLineEnd(h, combined, lane.length_m, held);
        moving_weight -= held;
      }
      int next[kMaxTurnSuccessors];
      double prior[kMaxTurnSuccessors];
      const int n =
          turnPrior(map, h.lane, turn_sigma_rad, kMaxTurnSuccessors, next, prior, h.from_road);
      for (int k = 0; k < n; ++k) {
        if (out >= static_cast<int>(scratch_.size())) break;
        RoadHypothesis child = h;
        child.lane = next[k];
        child.from_road = fromRoadAfter(lane, h.from_road);
        const RoadLane& into = map.lane(next[k]);
        if (lane.internal && !into.internal && combined.x(1) < into.speed_limit_mps)
          favourFreeFlow(child, exit_free_flow);
        child.weight = moving_weight * prior[k];
        for (AlongEstimate& e : child.model) e.x(0) -= lane.length_m;
        scratch_[out++] = child;
      }
    }
    // Merge in the scratch (it may hold more than kCapacity), then keep the heaviest.
    std::swap_ranges(scratch_.begin(), scratch_.begin() + std::min(out, kCapacity), items_.begin());
    if (out > kCapacity) {
      std::sort(
          scratch_.begin() + kCapacity, scratch_.begin() + out,
          [](const RoadHypothesis& a, const RoadHypothesis& b) { return a.weight > b.weight; });
      // Overflowing children replace the lightest kept ones when heavier.
      for (int i = kCapacity; i < out; ++i) {
        int lightest = 0;
        for (int k = 1; k < kCapacity; ++k)
          if (items_[k].weight < items_[lightest].weight) lightest = k;
        if (scratch_[i].weight > items_[lightest].weight) items_[lightest] = scratch_[i];
      }
    }
    count_ = std::min(out, kCapacity);
    mergeDuplicates(merge_distance_m);
    if (!split) break;
  }
}

void RoadHypotheses::foldBackBeforeLaneStarts(const RoadMap& map, double margin_m,
                                              double merge_distance_m) {
  bool folded = false;
  for (int i = 0; i < count_; ++i) {
    RoadHypothesis& h = items_[i];
    const RoadLane& lane = map.lane(h.lane);
    if (lane.predecessors.size() != 1 || !(h.combined().x(0) < -margin_m)) continue;
    const int back = lane.predecessors[0];
    const double length = map.lane(back).length_m;
    h.lane = back;
    if (!map.lane(back).internal) h.from_road = -1;  // the road before `back` is not known
    for (AlongEstimate& e : h.model) e.x(0) += length;
    folded = true;
  }
  if (folded) mergeDuplicates(merge_distance_m);
}

void RoadHypotheses::mergeDuplicates(double merge_distance_m) {
  for (int i = 0; i < count_; ++i) {
    for (int j = i + 1; j < count_;) {
      RoadHypothesis& a = items_[i];
      const RoadHypothesis& b = items_[j];
      if (a.lane != b.lane || std::abs(a.combined().x(0) - b.combined().x(0)) > merge_distance_m) {
        ++j;
        continue;
      }
      const double w = a.weight + b.weight;
      if (b.weight > a.weight) a.from_road = b.from_road;
      for (int m = 0; m < kRoadModels; ++m) {
        const double wa = a.weight * a.probability[m], wb = b.weight * b.probability[m];
        a.model[m] = mergeEstimates(wa, a.model[m], wb, b.model[m]);
        a.probability[m] = w > 0 ? (wa + wb) / w : 1.0 / kRoadModels;
      }
      a.weight = w;
      items_[j] = items_[--count_];
    }
  }
}

void RoadHypotheses::prune(int max_count, double min_weight) {
  std::sort(items_.begin(), items_.begin() + count_,
            [](const RoadHypothesis& a, const RoadHypothesis& b) { return a.weight > b.weight; });
  count_ = std::min(count_, std::max(0, max_count));
  if (count_ == 0) return;
  const double floor = items_[0].weight * min_weight;
  while (count_ > 0 && !(items_[count_ - 1].weight > floor)) --count_;
  double total = 0;
  for (int i = 0; i < count_; ++i) total += items_[i].weight;
  if (!(total > 0)) {
    count_ = 0;
    return;
  }
  for (int i = 0; i < count_; ++i) items_[i].weight /= total;
}

int RoadHypotheses::heaviest() const {
  int best = -1;
  for (int i = 0; i < count_; ++i)
    if (best < 0 || items_[i].weight > items_[best].weight) best = i;
  return best;
}

}  // namespace standoff::tracking
