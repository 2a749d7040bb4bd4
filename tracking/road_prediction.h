#pragma once
// Road-aware open-loop prediction: the car is carried along its lane and through junctions, on
// every branch weighted by its probability (or on the most likely one), with its speed shaped by
// the lanes' speed limits and, where they are known, by the traffic lights; a stopped car stays
// (or, at a known light, waits for green and for the queue ahead of it).
#include <Eigen/Core>

#include "tracking/road_hypotheses.h"
#include "tracking/road_map.h"
#include "tracking/road_signals.h"
#include "tracking/turn_prior.h"

namespace standoff::tracking {

struct RoadPredictionStart {
  int lane = -1;
  int from_road = -1;            // the road the car came from (RoadHypothesis::from_road)
  double s = 0, v = 0, a = 0;    // along the lane
  Eigen::Vector2d offset{0, 0};  // estimate minus its lane point, fades out
  bool stopped = false;
  // The probability that the car drives freely (the filter's free-flow model, road_hypothesis.h):
  // that share of its acceleration reverts to the free-road acceleration towards each lane's
  // limit, the rest to 0 (the Singer models).
  double free_flow = 0;
  double t_s = 0;  // chase time of the start (what the traffic lights show then)
  // The probability of this start among several (predictAlongRoad's mixture over lanes).
  double weight = 1;
  // The car's cruising speed over the lanes' limits (SUMO's speedFactor: a car drives at most
  // limit x factor on every lane): free drivers and pull-aways speed up to that, at most
  // speed_limit_factor.
  double speed_factor = 1;
};

// At most this many starts (lanes the car may be on now) in one prediction.
inline constexpr int kMaxPredictionStarts = 8;

struct RoadPredictionOptions {
  double Ts = 0.5;
  double alpha = 0.5;  // the along-road acceleration decays as exp(-alpha t)
  // The free-flow model (road_hypothesis.h): its a_max and settling rate.
  FreeFlowOptions free_flow;
  double speed_limit_factor = 1.2;  // drivers exceed limits by ~10 % (SUMO's speedFactor)
  double offset_decay_s = 2.0;      // the lateral offset of the estimate fades over this time
  // Without evidence past a split, a successor's weight is the turn prior (turn_prior.h).
  double turn_sigma_rad = kDefaultTurnSigmaRad;
  // true: the prediction is the weighted mean over the branches at every junction ahead (the
  // least squared error when the turn is unknown); false: the most likely branch only.
  bool branch_mixture = true;
  // With traffic lights known (road_signals.h): a branch reaching a line that shows red, or
  // yellow too late to pass (it could still brake at yellow_decel_mps2), waits there for green;
  // a stopped car waits for green and for the queue in front of it, which starts from the line
  // at start_wave_mps (the start-up shock wave of a signal queue is 4-6 m/s). Both then pull
  // away at launch_accel_mps2 up to the car's own limit (the lane's x RoadPredictionStart::
  // speed_factor; SUMO's passenger car: 2.6 accel, 4.5 decel).
  double launch_accel_mps2 = 2.6;
  double yellow_decel_mps2 = 4.5;
  double start_wave_mps = 5.0;
  // Slower than this (and not stopped) in front of a known light, the car is taken as in its
  // queue: the filter lags a pull-away by seconds (radar cross-range noise is ~20 m at 500 m).
  double queue_speed_mps = 2.0;
  // true: a branch brakes (at approach_decel_mps2) before the end of its lane for the link it
  // takes there, as SUMO's drivers do: so as to enter the next lane (a junction's turn) at most
  // at its limit, and on a link without the right of way (LinkPriority::Minor) to be down,
  // foe_visibility_m before the line, to the speed it could still stop from there (after which
  // it sees the way is clear and speeds up); at a stop sign to a halt at the line for
  // stop_sign_wait_s. A branch braked so pulls away at launch_accel_mps2. Branches choose their
  // way out (and split) where braking from their speed to a stop would begin, plus the
  // visibility distance and one period. false: the car drives on to the line and only then
  // slows for a turn (the behaviour before the option).
  bool junction_approach = true;
  double approach_decel_mps2 = 4.5;  // SUMO's passenger car: decel 4.5 m/s^2
  double foe_visibility_m = 4.5;     // SUMO's default for a link without the right of way
  double stop_sign_wait_s = 1.0;     // the halt at a stop sign before the car goes on
};

// The successor a car at the end of `lane` most likely takes: the one the hypotheses already
// weigh most (after a split), otherwise the turn prior's heaviest (turn_prior.h). -1 at a dead
// end.
int likelySuccessor(const RoadMap& map, const RoadHypotheses& hypotheses, int lane);

// The successors of `lane` (at most max) with their probabilities: the hypotheses' weights
// past a split when they have any, otherwise the heading-change prior. Returns the count.
int successorWeights(const RoadMap& map, const RoadHypotheses& hypotheses, int lane,
                     double turn_sigma_rad, int max, int* next, double* weight, int from_road = -1);

// Column k of positions = the position k periods ahead (k = 0 is the start itself). signals may
// be null (no light known: every line is passed).
void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadSignals* signals, const RoadPredictionStart& start,
                      const RoadPredictionOptions& options, Eigen::Ref<Eigen::Matrix2Xd> positions);

// The same from several starts at once (the lanes the car may be on, at most
// kMaxPredictionStarts, weights > 0 not necessarily normalised): column k is the mixture of
// their predictions, each branch weighted by its start's weight times its own. All starts must
// share t_s.
void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadSignals* signals, const RoadPredictionStart* starts, int count,
                      const RoadPredictionOptions& options, Eigen::Ref<Eigen::Matrix2Xd> positions);

}  // namespace standoff::tracking
