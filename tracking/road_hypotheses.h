#pragma once
// The fixed-capacity set of road hypotheses (a variable-structure multiple model): a hypothesis
// whose arc position passes its lane's end splits into one child per successor lane (weight
// shared by the turn prior of turn_prior.h, s carried over) and, at the stop line of a lane
// entering a junction, a child held at the line in the stopped model; children on the same lane
// near the same s merge (moment matched, weights added), and the weakest beyond the capacity or
// below a weight floor are pruned. Storage is inline: nothing here allocates.
#include <array>

#include "tracking/road_hypothesis.h"
#include "tracking/road_map.h"
#include "tracking/turn_prior.h"

namespace standoff::tracking {

class RoadHypotheses {
 public:
  static constexpr int kCapacity = 16;

  int size() const { return count_; }
  bool empty() const { return count_ == 0; }
  RoadHypothesis& operator[](int i) { return items_[i]; }
  const RoadHypothesis& operator[](int i) const { return items_[i]; }
  void clear() { count_ = 0; }
  // False (and h dropped) when full.
  bool add(const RoadHypothesis& h);

  // Splits at lane ends (repeatedly, for short internal lanes), then merges duplicates.
  // stop_line_probability: the share of a braking hypothesis (times the probability that its
  // acceleration is below -0.5 m/s^2) crossing the end of a lane that enters a junction (not an
  // internal lane) kept on that lane, stopped at its end. A car braking for a
  // red light or a give-way line stops there, but a filter whose speed lags the braking
  // predicts it over the line into the junction, where no hypothesis can come back: without
  // this child the track leaves the road until the off-road mode re-seeds it, tens of metres
  // off. A car that drives on takes the child's weight away within a few returns.
  // exit_free_flow: a child that leaves a junction onto a normal lane below its limit takes at
  // least this probability of the free-flow model (cars speed up out of a junction; a filter
  // that waits for the returns to show it lags them by metres per second).
  void splitAtLaneEnds(const RoadMap& map, double merge_distance_m,
                       double stop_line_probability = 0.0,
                       double turn_sigma_rad = kDefaultTurnSigmaRad, double exit_free_flow = 0.0);
  // Moves every hypothesis that the returns have put more than margin_m before the start of
  // its lane back onto that lane's only predecessor (s + the predecessor's length), then merges
  // duplicates. A car predicted over a line it had not reached (a queue it waited in while no
  // look saw it) otherwise stays on the one branch whose backward extension fits the road, and
  // a turn it then takes has no hypothesis; back on the approach lane it splits again, into
  // every branch, when it reaches the line.
  void foldBackBeforeLaneStarts(const RoadMap& map, double margin_m, double merge_distance_m);
  // Keeps the max_count heaviest with weight >= min_weight (relative to the heaviest), and
  // renormalises. Weights must be finite and >= 0.
  void prune(int max_count, double min_weight);
  // Index of the heaviest hypothesis (-1 when empty).
  int heaviest() const;

 private:
  void mergeDuplicates(double merge_distance_m);

  std::array<RoadHypothesis, kCapacity> items_;
  int count_ = 0;
  // Split children before merging and pruning: every successor of every hypothesis fits.
  // one more per hypothesis for the stop-line child.
  std::array<RoadHypothesis, 5 * kCapacity> scratch_;
};

}  // namespace standoff::tracking
