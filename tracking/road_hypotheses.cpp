#include "tracking/road_hypotheses.h"

#include <algorithm>
#include <cmath>

namespace standoff::tracking {
namespace {

constexpr int kMaxSplitPasses = 4;  // lanes shorter than one step's travel, chained

AlongEstimate mergeEstimates(double wa, const AlongEstimate& a, double wb, const AlongEstimate& b) {
  AlongEstimate out;
  const double total = wa + wb;
  if (total <= 0) return a;
  out.x = (wa * a.x + wb * b.x) / total;
  const AlongVector da = a.x - out.x, db = b.x - out.x;
  out.P = (wa * (a.P + da * da.transpose()) + wb * (b.P + db * db.transpose())) / total;
  return out;
}

}  // namespace

bool RoadHypotheses::add(const RoadHypothesis& h) {
  if (count_ >= kCapacity) return false;
  items_[count_++] = h;
  return true;
}

void RoadHypotheses::splitAtLaneEnds(const RoadMap& map, double merge_distance_m) {
  for (int pass = 0; pass < kMaxSplitPasses; ++pass) {
    int out = 0;
    bool split = false;
    for (int i = 0; i < count_; ++i) {
      const RoadHypothesis& h = items_[i];
      const RoadLane& lane = map.lane(h.lane);
      const double s = h.combined().x(0);
      if (s <= lane.length_m || lane.successors.empty()) {
        if (out < static_cast<int>(scratch_.size())) scratch_[out++] = h;
        continue;
      }
      split = true;
      const double share = h.weight / lane.successors.size();
      for (int next : lane.successors) {
        if (out >= static_cast<int>(scratch_.size())) break;
        RoadHypothesis child = h;
        child.lane = next;
        child.weight = share;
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
