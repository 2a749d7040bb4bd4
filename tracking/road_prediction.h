#pragma once
// Road-aware open-loop prediction: the car is carried along its lane and through junctions, on
// every branch weighted by its probability (or on the most likely one), with its speed shaped by
// the lanes' speed limits; a stopped car stays.
#include <Eigen/Core>

#include "tracking/road_hypotheses.h"
#include "tracking/road_map.h"
#include "tracking/turn_prior.h"

namespace standoff::tracking {

struct RoadPredictionStart {
  int lane = -1;
  double s = 0, v = 0, a = 0;    // along the lane
  Eigen::Vector2d offset{0, 0};  // estimate minus its lane point, fades out
  bool stopped = false;
};

struct RoadPredictionOptions {
  double Ts = 0.5;
  double alpha = 0.5;               // the along-road acceleration decays as exp(-alpha t)
  double speed_limit_factor = 1.2;  // drivers exceed limits by ~10 % (SUMO's speedFactor)
  double offset_decay_s = 2.0;      // the lateral offset of the estimate fades over this time
  // Without evidence past a split, a successor's weight is the turn prior (turn_prior.h).
  double turn_sigma_rad = kDefaultTurnSigmaRad;
  // true: the prediction is the weighted mean over the branches at every junction ahead (the
  // least squared error when the turn is unknown); false: the most likely branch only.
  bool branch_mixture = true;
};

// The successor a car at the end of `lane` most likely takes: the one the hypotheses already
// weigh most (after a split), otherwise the one with the least heading change. -1 at a dead end.
int likelySuccessor(const RoadMap& map, const RoadHypotheses& hypotheses, int lane);

// The successors of `lane` (at most max) with their probabilities: the hypotheses' weights
// past a split when they have any, otherwise the heading-change prior. Returns the count.
int successorWeights(const RoadMap& map, const RoadHypotheses& hypotheses, int lane,
                     double turn_sigma_rad, int max, int* next, double* weight);

// Column k of positions = the position k periods ahead (k = 0 is the start itself).
void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadPredictionStart& start, const RoadPredictionOptions& options,
                      Eigen::Ref<Eigen::Matrix2Xd> positions);

}  // namespace standoff::tracking
