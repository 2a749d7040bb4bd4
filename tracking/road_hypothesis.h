#pragma once
// One road hypothesis: the car is on lane `lane` with along-road state (s, v, a) (arc position,
// speed, acceleration), held by four models that an IMM mixes every step:
//   cruise:    a quiet Singer process along the lane (steady driving),
//   manoeuvre: a lively one (braking, pulling away, slowing for a turn),
//   stopped:   s constant up to a creep noise, v = a = 0 (queues, red lights),
//   free flow: a driver on a free road, who speeds up towards the lane's limit: the Singer
//              acceleration reverts to the free-road acceleration of the intelligent driver
//              model, a_max (1 - (v / v_limit)^4), instead of to 0 (a car pulling away at green
//              or out of a turn keeps accelerating; a Singer model expects it to stop doing so
//              within 1 / alpha, and its estimate lags the car by metres per second).
// The lateral position inside the lane is not state: the radar sees the car anywhere across the
// lane, so a lateral offset of variance lateral_variance (width^2 / 12, uniform over the lane,
// plus the map's own error) is added to the measurement noise through the radar's Jacobian.
#include <string>

#include <Eigen/Core>

#include "tracking/road_map.h"
#include "tracking/types.h"

namespace standoff::tracking {

using AlongVector = Eigen::Vector3d;  // (s, v, a)
using AlongMatrix = Eigen::Matrix3d;

enum RoadModel { kCruise = 0, kManoeuvre = 1, kStopped = 2, kFreeFlow = 3, kRoadModels = 4 };

struct AlongEstimate {
  AlongVector x = AlongVector::Zero();
  AlongMatrix P = AlongMatrix::Identity();
};

struct RoadHypothesis {
  int lane = -1;
  // The road (RoadLane::road) of the normal lane the car left last through a junction: the road
  // it came from (-1 when unknown). The turn prior at its lane's end may depend on it.
  int from_road = -1;
  double weight = 0;                     // among the road hypotheses, normalised to 1
  AlongEstimate model[kRoadModels];      // per model, conditioned on that model
  double probability[kRoadModels] = {};  // model probabilities within the hypothesis, sum 1

  // The moment-matched (s, v, a) of the models.
  AlongEstimate combined() const;
};

// The free-flow model: a driver on a free road speeds up towards his lane's limit. Its
// acceleration settles (at alpha [1/s], with sigma_a [m/s^2] around it) on the free-road
// acceleration of the intelligent driver model, a_max (1 - (v / v_limit)^4) with a_max =
// accel_mps2 (SUMO's passenger car: accel 2.6 m/s^2). p_to_free is the share of the other moving
// models' cars that start driving freely per period, p_to_cruise and p_to_manoeuvre the share of
// free drivers that stop doing so, pull_away_share the share of a stopped car's pull-away that is
// free (the rest is manoeuvre). Measured: without it the fused speed lagged cars accelerating out
// of junctions and away from lights by ~5 m/s (RMS).
struct FreeFlowOptions {
  double accel_mps2 = 2.6;
  double alpha = 2.0;
  double sigma_a = 0.5;
  double p_to_free = 0.02;
  double p_to_cruise = 0.05;
  double p_to_manoeuvre = 0.02;
  double pull_away_share = 0.5;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

// The free-road acceleration a_max (1 - (v / v_limit)^4) at speed v >= 0 on a lane whose limit
// is v_limit > 0 (negative above the limit).
double freeRoadAcceleration(double a_max, double v, double v_limit);

// The along-road models' matrices for a filter period, computed once.
struct AlongModels {
  double Ts = 0.5;
  double stop_speed_mps = 2.0;
  // F[kFreeFlow] is the free-flow model's Singer part; freeFlowStep() adds its drift.
  AlongMatrix F[kRoadModels];
  AlongMatrix Q[kRoadModels];
  Eigen::Matrix4d transition;  // transition(i, j) = P(model j at k+1 | model i at k)
  double free_accel_mps2 = FreeFlowOptions().accel_mps2;
  // The stopped model's state as the manoeuvre model takes it over (v = 0, a ~ N(mean, var)).
  double pull_away_mean_mps2 = 1.5;
  double pull_away_variance = 1.0;
};

struct AlongModelOptions {
  double Ts = 0.5;
  double alpha = 0.5;              // manoeuvre rate of both moving models [1/s]
  double cruise_sigma_a = 0.3;     // [m/s^2]
  double manoeuvre_sigma_a = 2.0;  // [m/s^2]
  double creep_sigma_m = 0.05;     // per period
  double p_cruise_to_manoeuvre = 0.05;
  double p_manoeuvre_to_cruise = 0.1;
  double p_move_to_stop = 0.03;  // from either moving model, when slow (below)
  // A car can only be stopped next period if it is nearly stopped now (braking at ~4.5 m/s^2
  // takes ~2 m/s off in 0.5 s): the moving-to-stopped probability is p_move_to_stop times the
  // probability that |v| is below this. Without it the stopped model keeps a share of a fast
  // car's estimate (its one-step lag is small against the radar's noise) and drags the speed.
  double stop_speed_mps = 2.0;
  double p_stop_to_move = 0.05;  // into the manoeuvre model
  // A stopped car can only start by accelerating forward: the stopped model hands the
  // manoeuvre model its state with this acceleration [m/s^2] (SUMO's cars pull away at up to
  // ~2.6) and spread, instead of a = 0. With a = 0 the manoeuvre model needs seconds of returns
  // to find the acceleration, and the track falls tens of metres behind every car leaving a
  // light while the stopped model still explains the returns.
  double pull_away_mean_mps2 = 1.5;
  double pull_away_sigma_mps2 = 1.0;
  FreeFlowOptions free_flow;
};

AlongModels makeAlongModels(const AlongModelOptions& options);

// The free-flow model's mean step from x on a lane whose limit is v_limit (> 0), and its
// Jacobian (the model is nonlinear in the speed): with u = a_max (1 - (v / v_limit)^4) held over
// the period, x' = F (x - (0, 0, u)) + (u T^2 / 2, u T, u).
AlongVector freeFlowStep(const AlongModels& models, const AlongVector& x, double v_limit,
                         AlongMatrix* jacobian);

// IMM interaction and prediction of the models of h. p_stop_to_move >= 0 replaces the models'
// stopped-to-moving probability for this period (a known light in front of the car: it cannot
// start at red, and starts soon once its queue moves at green).
// v_limit: the car's own limit on h's lane (the lane's times the car's speed factor), which the
// free-flow model speeds up towards.
void predictHypothesis(const AlongModels& models, RoadHypothesis& h, double v_limit,
                       double p_stop_to_move = -1);

// Measurement update of both models of h against a range/azimuth return; returns the log
// likelihood of the return under the hypothesis (its models mixed by their probabilities,
// times the probability that a car in the moving model does not drive backwards).
double updateHypothesis(const RoadMap& map, double lateral_variance, const Measurement& z,
                        const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R,
                        RoadHypothesis& h);

// The planar estimate projected onto a lane at arc position s: the along-lane components of
// position, velocity and acceleration and their covariance.
AlongEstimate alongLane(const RoadMap& map, int lane, double s, const Track& planar);

// Probability that the speed of an along-road estimate is not negative. Cars drive with their
// lane, so the moving models carry this truncation: a hypothesis on the opposite lane fits the
// positions with a negative speed and fades out once the speed is known.
double forwardProbability(const AlongEstimate& e);

// Moment-matched (1 - beta) a + beta b.
AlongEstimate blend(const AlongEstimate& a, const AlongEstimate& b, double beta);

// The Cartesian 6-state (x, vx, ax, y, vy, ay) of an along-road estimate on a lane, with the
// lateral variance across the lane and floors across it for velocity and acceleration (the
// lane's heading is not exact and lanes curve), so that the covariance is positive definite.
Track toCartesian(const RoadMap& map, int lane, const AlongEstimate& e, double lateral_variance);

// The moment-matched Gaussian of n weighted tracks (weights need not be normalised; their sum
// must be > 0): mean sum w x, covariance sum w (P + (x - mean)(x - mean)^T).
Track mixtureOf(const Track* tracks, const double* weights, int n);

}  // namespace standoff::tracking
