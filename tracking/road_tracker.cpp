#include "tracking/road_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "tracking/radar.h"
#include "tracking/target_prediction.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kLog2Pi = 1.8378770664093453;
// What fuse() leaves of the lateral variance when it takes the common part out [m^2]: keeps
// the tracks positive definite across the lane.
constexpr double kLateralKept = 0.01;
// Two position estimates of one car whose difference exceeds this (chi-square, 2 degrees of
// freedom, 99.99 %) under the sum of their covariances do not describe the same Gaussian: at
// least one sits on a wrong lane or branch.
constexpr double kDisagreementGate = 18.4;

double positionDistance2(const Track& a, const Track& b) {
  const Eigen::Vector2d d = positionOf(a.x) - positionOf(b.x);
  Eigen::Matrix2d S;
  S << a.P(kPosX, kPosX) + b.P(kPosX, kPosX), a.P(kPosX, kPosY) + b.P(kPosX, kPosY),
      a.P(kPosY, kPosX) + b.P(kPosY, kPosX), a.P(kPosY, kPosY) + b.P(kPosY, kPosY);
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success) return 0.0;
  return d.dot(llt.solve(d));
}

bool probability(double p) { return p >= 0.0 && p <= 1.0; }

bool allFinite(const Measurement& z, const Eigen::Vector2d& uav_pos, const Eigen::Matrix2d& R) {
  return std::isfinite(z.range_m) && std::isfinite(z.azimuth_rad) && uav_pos.allFinite() &&
         R.allFinite();
}

double logSumExp(double a, double b) {
  const double m = std::max(a, b);
  if (m == kNegInf) return m;
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

// Log likelihood of a return under the EKF's predicted track (before its update).
double offRoadLogLikelihood(const Track& t, const Measurement& z, const Eigen::Vector2d& uav_pos,
                            const Eigen::Matrix2d& R) {
  const Eigen::Vector2d h = radarPrediction(t.x, uav_pos);
  const Eigen::Matrix<double, 2, 6> H = radarJacobian(t.x, uav_pos);
  const Eigen::Vector2d nu = radarInnovation(z, h);
  Eigen::Matrix2d S = H * t.P * H.transpose() + R;
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success || !nu.allFinite()) return kNegInf;
  const Eigen::Matrix2d L = llt.matrixL();
  return -0.5 * nu.dot(llt.solve(nu)) - kLog2Pi - std::log(L(0, 0) * L(1, 1));
}

// Adds variance across `normal` to a track's position block (a negative one takes it out).
void shiftLateral(Track& t, const Eigen::Vector2d& normal, double variance) {
  t.P(kPosX, kPosX) += variance * normal.x() * normal.x();
  t.P(kPosX, kPosY) += variance * normal.x() * normal.y();
  t.P(kPosY, kPosX) += variance * normal.x() * normal.y();
  t.P(kPosY, kPosY) += variance * normal.y() * normal.y();
}

bool positiveDefinite(const TargetMatrix& P) {
  return Eigen::LLT<TargetMatrix>(P).info() == Eigen::Success;
}

}  // namespace

std::string RoadTrackerOptions::validate() const {
  const std::string ekf = off_road.validate();
  if (!ekf.empty()) return "off_road." + ekf;
  if (!std::isfinite(along_alpha) || along_alpha < 0) return "along_alpha must be finite and >= 0";
  if (!std::isfinite(cruise_sigma_a) || cruise_sigma_a <= 0)
    return "cruise_sigma_a must be finite and > 0";
  if (!std::isfinite(manoeuvre_sigma_a) || manoeuvre_sigma_a <= 0)
    return "manoeuvre_sigma_a must be finite and > 0";
  if (!probability(p_cruise_to_manoeuvre)) return "p_cruise_to_manoeuvre must be in [0, 1]";
  if (!probability(p_manoeuvre_to_cruise)) return "p_manoeuvre_to_cruise must be in [0, 1]";
  if (!std::isfinite(stopped_creep_sigma_m) || stopped_creep_sigma_m <= 0)
    return "stopped_creep_sigma_m must be finite and > 0";
  if (!probability(p_move_to_stop)) return "p_move_to_stop must be in [0, 1]";
  if (!probability(p_stop_to_move)) return "p_stop_to_move must be in [0, 1]";
  if (const std::string free = free_flow.validate(); !free.empty()) return free;
  // Every row of the models' transition matrix must be a distribution.
  if (p_cruise_to_manoeuvre + p_move_to_stop + free_flow.p_to_free > 1 ||
      p_manoeuvre_to_cruise + p_move_to_stop + free_flow.p_to_free > 1 ||
      free_flow.p_to_cruise + free_flow.p_to_manoeuvre + p_move_to_stop > 1)
    return "p_move_to_stop plus a moving model's switch probabilities must not exceed 1";
  if (!probability(p_road_to_off)) return "p_road_to_off must be in [0, 1]";
  if (!probability(p_off_to_road)) return "p_off_to_road must be in [0, 1]";
  if (!std::isfinite(map_sigma_m) || map_sigma_m < 0) return "map_sigma_m must be finite and >= 0";
  if (!std::isfinite(candidate_radius_m) || candidate_radius_m <= 0)
    return "candidate_radius_m must be finite and > 0";
  if (max_hypotheses < 1 || max_hypotheses > RoadHypotheses::kCapacity)
    return "max_hypotheses must be in [1, " + std::to_string(RoadHypotheses::kCapacity) + "]";
  if (!(min_relative_weight >= 0 && min_relative_weight < 1))
    return "min_relative_weight must be in [0, 1)";
  if (!std::isfinite(merge_distance_m) || merge_distance_m < 0)
    return "merge_distance_m must be finite and >= 0";
  if (!(p_lane_change >= 0 && p_lane_change <= 0.25)) return "p_lane_change must be in [0, 0.25]";
  if (!(p_stop_at_line >= 0 && p_stop_at_line < 1)) return "p_stop_at_line must be in [0, 1)";
  if (!(turn_sigma_rad > 0 && turn_sigma_rad <= 10)) return "turn_sigma_rad must be in (0, 10]";
  if (!(exit_free_flow >= 0 && exit_free_flow <= 1)) return "exit_free_flow must be in [0, 1]";
  if (!(std::isfinite(pull_away_mean_mps2) && std::abs(pull_away_mean_mps2) <= 10))
    return "pull_away_mean_mps2 must be in [-10, 10]";
  if (!(pull_away_sigma_mps2 >= 0 && pull_away_sigma_mps2 <= 10))
    return "pull_away_sigma_mps2 must be in [0, 10]";
  if (!probability(p_stop_to_move_at_red)) return "p_stop_to_move_at_red must be in [0, 1]";
  if (!probability(p_stop_to_move_at_green)) return "p_stop_to_move_at_green must be in [0, 1]";
  if (!(start_wave_mps > 0 && start_wave_mps <= 100)) return "start_wave_mps must be in (0, 100]";
  if (!probability(reseed_road_probability)) return "reseed_road_probability must be in [0, 1]";
  if (!(speed_factor_prior_s > 0 && std::isfinite(speed_factor_prior_s)))
    return "speed_factor_prior_s must be finite and > 0";
  if (!(speed_factor_memory_s > 0 && std::isfinite(speed_factor_memory_s)))
    return "speed_factor_memory_s must be finite and > 0";
  if (prediction_lanes < 1 || prediction_lanes > kMaxPredictionStarts)
    return "prediction_lanes must be in [1, " + std::to_string(kMaxPredictionStarts) + "]";
  if (!probability(predict_on_road_probability))
    return "predict_on_road_probability must be in [0, 1]";
  return {};
}

namespace {
AlongModelOptions alongModelOptions(const RoadTrackerOptions& o) {
  AlongModelOptions a;
  a.Ts = o.off_road.Ts;
  a.alpha = o.along_alpha;
  a.cruise_sigma_a = o.cruise_sigma_a;
  a.manoeuvre_sigma_a = o.manoeuvre_sigma_a;
  a.creep_sigma_m = o.stopped_creep_sigma_m;
  a.p_cruise_to_manoeuvre = o.p_cruise_to_manoeuvre;
  a.p_manoeuvre_to_cruise = o.p_manoeuvre_to_cruise;
  a.p_move_to_stop = o.p_move_to_stop;
  a.p_stop_to_move = o.p_stop_to_move;
  a.pull_away_mean_mps2 = o.pull_away_mean_mps2;
  a.pull_away_sigma_mps2 = o.pull_away_sigma_mps2;
  a.free_flow = o.free_flow;
  return a;
}

const RoadTrackerOptions& checked(const RoadTrackerOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw std::invalid_argument("RoadTrackerOptions: " + problem);
  return options;
}
}  // namespace

RoadTracker::RoadTracker(std::shared_ptr<const RoadMap> map, const RoadTrackerOptions& options,
                         int max_partners, std::shared_ptr<const RoadSignals> signals)
    : map_(std::move(map)),
      signals_(std::move(signals)),
      options_(checked(options)),
      along_(makeAlongModels(alongModelOptions(options))),
      off_road_(options.off_road) {
  if (!map_) throw std::invalid_argument("RoadTracker: the road map is null");
  prediction_.Ts = options.off_road.Ts;
  prediction_.alpha = options.along_alpha;
  prediction_.turn_sigma_rad = options.turn_sigma_rad;
  prediction_.start_wave_mps = options.start_wave_mps;
  prediction_.free_flow = options.free_flow;
  prediction_.junction_approach = options.junction_approach;
  partners_.reserve(std::max(0, max_partners));
  fusion_scratch_.reserve(std::max(0, max_partners));
  disagreeing_.reserve(std::max(0, max_partners) + 1);
  vote_weights_.resize(std::max(0, max_partners) + 1);
}

double RoadTracker::stopToMoveProbability(const RoadHypothesis& h) const {
  if (!signals_) return -1;
  const LightAhead ahead = lightAhead(*map_, *signals_, h.lane, h.model[kStopped].x(0));
  if (ahead.lane < 0) return -1;
  const SignalState state = signals_->state(ahead.lane, ahead.toward, chaseTime());
  switch (state.aspect) {
    case SignalAspect::Stop:
    case SignalAspect::Yellow:
      return options_.p_stop_to_move_at_red;
    case SignalAspect::Go:
      // Once the queue's start wave has reached the car.
      if (state.since_s >= ahead.to_line_m / options_.start_wave_mps)
        return options_.p_stop_to_move_at_green;
      return -1;
    default:
      return -1;
  }
}

double RoadTracker::lateralVariance(int lane) const {
  const double w = map_->lane(lane).width_m;
  return w * w / 12.0 + options_.map_sigma_m * options_.map_sigma_m;
}

bool RoadTracker::step(const std::optional<Measurement>& z, const Eigen::Vector2d& uav_pos,
                       const Eigen::Matrix2d& R) {
  ++steps_;  // the chase clock, for the traffic lights
  const bool valid = z.has_value() && allFinite(*z, uav_pos, R);
  if (!off_road_.initialised()) {
    if (!valid || off_road_.update(*z, uav_pos, R) != UpdateStatus::Initialised) return false;
    seedFromOffRoad();
    road_probability_ = hypotheses_.empty() ? 0.0 : 0.5;
    updateMoments();
    return true;
  }

  // Interaction and prediction of every mode.
  const bool on_map = !hypotheses_.empty();
  const double mu = on_map ? road_probability_ : 0.0;
  const double prior_road =
      on_map ? (1.0 - options_.p_road_to_off) * mu + options_.p_off_to_road * (1.0 - mu) : 0.0;
  if (on_map) {
    mixIntoRoad(prior_road);
    mixIntoOffRoad();
  }
  off_road_.predict();
  for (int i = 0; i < hypotheses_.size(); ++i)
    // The free-flow model speeds up towards the car's own limit (speedFactor() x the lane's).
    predictHypothesis(along_, hypotheses_[i],
                      speed_factor_ * map_->lane(hypotheses_[i].lane).speed_limit_mps,
                      stopToMoveProbability(hypotheses_[i]));
  hypotheses_.splitAtLaneEnds(*map_, options_.merge_distance_m, options_.p_stop_at_line,
                              options_.turn_sigma_rad, options_.exit_free_flow);

  bool used = false;
  if (!valid) {
    road_probability_ = prior_road;
  } else {
    const double log_off = offRoadLogLikelihood(off_road_.track(), *z, uav_pos, R);
    used = off_road_.update(*z, uav_pos, R) == UpdateStatus::Accepted;
    double log_road = kNegInf;
    for (int i = 0; i < hypotheses_.size(); ++i) {
      RoadHypothesis& h = hypotheses_[i];
      const double log_l = updateHypothesis(*map_, lateralVariance(h.lane), *z, uav_pos, R, h);
      h.weight = std::log(std::max(h.weight, 1e-300)) + log_l;  // log weight until normalised
      log_road = logSumExp(log_road, h.weight);
    }
    for (int i = 0; i < hypotheses_.size(); ++i)
      hypotheses_[i].weight =
          std::isfinite(log_road) ? std::exp(hypotheses_[i].weight - log_road) : 0.0;
    const double joint_road = prior_road > 0 ? std::log(prior_road) + log_road : kNegInf;
    const double joint_off = prior_road < 1 ? std::log(1.0 - prior_road) + log_off : kNegInf;
    const double total = logSumExp(joint_road, joint_off);
    road_probability_ = std::isfinite(total) ? std::exp(joint_road - total) : prior_road;
  }
  if (options_.fold_back_margin_m > 0)
    hypotheses_.foldBackBeforeLaneStarts(*map_, options_.fold_back_margin_m,
                                         options_.merge_distance_m);
  hypotheses_.prune(options_.max_hypotheses, options_.min_relative_weight);
  changeLanes();
  if (hypotheses_.empty()) road_probability_ = 0.0;
  if (hypotheses_.empty() ||
      (road_probability_ < options_.reseed_road_probability && !nearestLaneIsHypothesised()))
    seedFromOffRoad();
  updateMoments();
  if (options_.learn_speed_factor && used) learnSpeedFactor();
  return used;
}

namespace {
// Cruising, for the speed factor: the likeliest hypothesis sure of a moving car (not stopped,
// not accelerating) on a normal lane, its speed known to this and between these shares of the
// limit (slower: a queue; faster: a map whose limit is wrong).
constexpr double kCruiseMaxAcceleration = 0.3;  // m/s^2
constexpr double kCruiseMaxSpeedSigma = 2.5;    // m/s: one UAV's estimate; the mean averages it
constexpr double kCruiseMaxStopped = 0.05;
constexpr double kCruiseMinShare = 0.6, kCruiseMaxShare = 1.5;
}  // namespace

void RoadTracker::learnSpeedFactor() {
  const int best = hypotheses_.heaviest();
  if (best < 0 || road_probability_ < options_.predict_on_road_probability) return;
  const RoadHypothesis& h = hypotheses_[best];
  const RoadLane& lane = map_->lane(h.lane);
  if (lane.internal || !(lane.speed_limit_mps > 0) || h.probability[kStopped] > kCruiseMaxStopped)
    return;
  const AlongEstimate e = h.combined();
  const double share = e.x(1) / lane.speed_limit_mps;
  // Written so that a NaN anywhere fails the test and never reaches the mean.
  const bool cruising = std::fabs(e.x(2)) <= kCruiseMaxAcceleration &&
                        e.P(1, 1) <= kCruiseMaxSpeedSigma * kCruiseMaxSpeedSigma &&
                        share >= kCruiseMinShare && share <= kCruiseMaxShare;
  if (!cruising) return;
  // A running mean with the prior's weight, then an exponential memory (a memory shorter than
  // a period is the last share alone).
  const double Ts = options_.off_road.Ts;
  cruising_s_ += Ts;
  const double weight = std::min(1.0, std::max(Ts / (cruising_s_ + options_.speed_factor_prior_s),
                                               Ts / options_.speed_factor_memory_s));
  speed_factor_ += weight * (share - speed_factor_);
}

void RoadTracker::mixIntoOffRoad() {
  // The share of the off-road mode's mixed prior that comes from the road mode.
  const double mu = road_probability_;
  const double from_road = options_.p_road_to_off * mu;
  const double total = from_road + (1.0 - options_.p_off_to_road) * (1.0 - mu);
  if (!(total > 0) || from_road <= 0) return;
  const Track tracks[2] = {road_track_, off_road_.track()};
  const double weights[2] = {from_road / total, 1.0 - from_road / total};
  off_road_.assign(mixtureOf(tracks, weights, 2));
}

void RoadTracker::mixIntoRoad(double prior_road) {
  // The share of the road mode's mixed prior that comes from the off-road mode: each
  // hypothesis takes the off-road estimate projected onto its lane.
  const double beta =
      prior_road > 0 ? options_.p_off_to_road * (1.0 - road_probability_) / prior_road : 0.0;
  if (!(beta > 1e-6)) return;
  const Track off = off_road_.track();
  for (int i = 0; i < hypotheses_.size(); ++i) {
    RoadHypothesis& h = hypotheses_[i];
    const LaneMatch m = map_->project(h.lane, positionOf(off.x));
    const AlongEstimate projected = alongLane(*map_, h.lane, m.s, off);
    for (int j = 0; j < kRoadModels; ++j) h.model[j] = blend(h.model[j], projected, beta);
  }
}

bool RoadTracker::nearestLaneIsHypothesised() const {
  const LaneMatch m = map_->nearest(positionOf(off_road_.state()), options_.candidate_radius_m);
  if (m.lane < 0) return true;  // nothing to seed from
  for (int i = 0; i < hypotheses_.size(); ++i)
    if (hypotheses_[i].lane == m.lane) return true;
  return false;
}

namespace {
// Lanes whose centre lines lie between these multiples of the lane width apart are neighbours
// (the next lane of a road lies one width away; internal lanes that fan out of one point are
// branches, not neighbours), when their directions agree within ~25 degrees.
constexpr double kNeighbourMin = 0.5, kNeighbourMax = 1.5;
constexpr double kNeighbourCos = 0.9;
}  // namespace

void RoadTracker::changeLanes() {
  const double p = options_.p_lane_change;
  if (!(p > 0)) return;
  const int existing = hypotheses_.size();
  for (int i = 0; i < existing; ++i) changed_weights_[i] = hypotheses_[i].weight;
  for (int i = 0; i < existing; ++i) {
    const RoadHypothesis& h = hypotheses_[i];
    const RoadLane& lane = map_->lane(h.lane);
    const double s = h.combined().x(0);
    if (s < 0 || s > lane.length_m) continue;  // not on the lane proper (a split is due)
    const LanePose pose = map_->pointAt(h.lane, s);
    const int found = map_->candidates(pose.position, kNeighbourMax * lane.width_m, matches_.data(),
                                       static_cast<int>(matches_.size()));
    for (int c = 0; c < found; ++c) {
      const LaneMatch& m = matches_[c];
      if (m.lane == h.lane || m.distance < kNeighbourMin * lane.width_m) continue;
      if (map_->pointAt(m.lane, m.s).tangent.dot(pose.tangent) < kNeighbourCos) continue;
      int target = -1;
      for (int k = 0; k < hypotheses_.size() && target < 0; ++k)
        if (hypotheses_[k].lane == m.lane) target = k;
      if (target < 0) {
        RoadHypothesis child = h;
        child.lane = m.lane;
        child.weight = 0;
        for (AlongEstimate& e : child.model) e.x(0) += m.s - s;
        if (!hypotheses_.add(child)) continue;
        target = hypotheses_.size() - 1;
        changed_weights_[target] = 0;
      }
      const double moved = p * h.weight;
      changed_weights_[i] -= moved;
      changed_weights_[target] += moved;
    }
  }
  double total = 0;
  for (int i = 0; i < hypotheses_.size(); ++i) total += std::max(0.0, changed_weights_[i]);
  if (!(total > 0)) return;
  for (int i = 0; i < hypotheses_.size(); ++i)
    hypotheses_[i].weight = std::max(0.0, changed_weights_[i]) / total;
  hypotheses_.prune(options_.max_hypotheses, options_.min_relative_weight);
}

void RoadTracker::seedFromOffRoad() {
  const Track t = off_road_.track();
  const Eigen::Vector2d p = positionOf(t.x);
  const double sigma = std::sqrt(t.P(kPosX, kPosX) + t.P(kPosY, kPosY));
  const double radius = std::min(options_.candidate_radius_m, 3.0 * sigma + 10.0);
  const int found = map_->candidates(p, radius, matches_.data(),
                                     std::min<int>(options_.max_hypotheses, matches_.size()));
  hypotheses_.clear();
  for (int i = 0; i < found; ++i) {
    const LaneMatch& m = matches_[i];
    const Eigen::Vector2d tangent = map_->pointAt(m.lane, m.s).tangent;
    const Eigen::Vector2d normal(-tangent.y(), tangent.x());
    RoadHypothesis h;
    h.lane = m.lane;
    const AlongEstimate moving = alongLane(*map_, m.lane, m.s, t);
    h.model[kCruise] = h.model[kManoeuvre] = h.model[kFreeFlow] = moving;
    h.model[kStopped].x = AlongVector(m.s, 0, 0);
    h.model[kStopped].P = AlongVector(moving.P(0, 0), 1e-4, 1e-4).asDiagonal();
    h.probability[kCruise] = 0.4;
    h.probability[kManoeuvre] = 0.3;
    h.probability[kFreeFlow] = 0.2;
    h.probability[kStopped] = 0.1;
    // Prior weight: how well the lane explains the estimate across it.
    const double across = t.P(kPosX, kPosX) * normal.x() * normal.x() +
                          2 * t.P(kPosX, kPosY) * normal.x() * normal.y() +
                          t.P(kPosY, kPosY) * normal.y() * normal.y() + lateralVariance(m.lane);
    h.weight = std::exp(-0.5 * m.distance * m.distance / across) * forwardProbability(moving);
    hypotheses_.add(h);
  }
  hypotheses_.prune(options_.max_hypotheses, options_.min_relative_weight);
}

void RoadTracker::updateMoments() {
  const Track off = off_road_.track();
  int n = 0;
  for (int i = 0; i < hypotheses_.size(); ++i) {
    const RoadHypothesis& h = hypotheses_[i];
    for (int m = 0; m < kRoadModels; ++m) {
      const double w = h.weight * h.probability[m];
      if (!(w > 0)) continue;
      components_[n] = toCartesian(*map_, h.lane, h.model[m], lateralVariance(h.lane));
      component_weights_[n++] = w;
    }
  }
  if (n == 0) {
    road_probability_ = 0;
    road_track_ = off;
    local_track_ = off;
    return;
  }
  road_track_ = mixtureOf(components_.data(), component_weights_.data(), n);
  const Track modes[2] = {road_track_, off};
  const double weights[2] = {road_probability_, 1.0 - road_probability_};
  local_track_ = mixtureOf(modes, weights, 2);
}

void RoadTracker::addPartner(const Track& track, int age_steps) {
  Track t = track;
  const TargetMatrix& F = off_road_.transition();
  const TargetMatrix& Q = off_road_.processNoise();
  for (int age = age_steps; age > 0; --age) {
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + Q;
  }
  partners_.push_back(t);
}

double RoadTracker::commonLateral(Eigen::Vector2d& normal) const {
  const int best = hypotheses_.heaviest();
  if (best < 0 || road_probability_ < options_.predict_on_road_probability) return 0.0;
  const RoadHypothesis& h = hypotheses_[best];
  const Eigen::Vector2d t = map_->pointAt(h.lane, h.combined().x(0)).tangent;
  normal = Eigen::Vector2d(-t.y(), t.x());
  return road_probability_ * std::max(0.0, lateralVariance(h.lane) - kLateralKept);
}

bool RoadTracker::fuse(Track& fused) const {
  if (!off_road_.initialised()) {
    if (partners_.empty()) return false;
    fused = partners_.front();
    return true;
  }
  if (partners_.empty()) {
    fused = local_track_;
    return true;
  }
  Eigen::Vector2d normal(0, 0);
  double common = commonLateral(normal);
  // The lateral error is the same car's offset in every track: fusing it as if independent
  // would shrink it. Take it out of every track (where they stay positive definite) and add
  // it back once.
  Track own = local_track_;
  fusion_scratch_.clear();
  for (const Track& p : partners_) fusion_scratch_.push_back(p);
  if (common > 0) {
    shiftLateral(own, normal, -common);
    bool ok = positiveDefinite(own.P);
    for (Track& p : fusion_scratch_) {
      shiftLateral(p, normal, -common);
      ok = ok && positiveDefinite(p.P);
    }
    if (!ok) {
      common = 0;
      own = local_track_;
      for (std::size_t i = 0; i < partners_.size(); ++i) fusion_scratch_[i] = partners_[i];
    }
  }
  // A partner whose track disagrees with ours is on another lane or branch than we are (one of
  // us is wrong): fusing the two as independent views of one Gaussian would be sure of a point
  // between them. It stays out of the fusion, and the result is the mixture of the fused track
  // and the disagreeing ones, so its covariance carries their spread.
  int kept = 0;
  disagreeing_.clear();
  for (std::size_t i = 0; i < fusion_scratch_.size(); ++i) {
    if (positionDistance2(own, fusion_scratch_[i]) > kDisagreementGate)
      disagreeing_.push_back(fusion_scratch_[i]);
    else
      fusion_scratch_[kept++] = fusion_scratch_[i];
  }
  fusion_scratch_.resize(kept);
  if (kept == 0)
    fused = own;
  else
    fused =
        kept == 1 ? fuseTwoTracks(own, fusion_scratch_.front()) : fuseTracks(own, fusion_scratch_);
  if (!disagreeing_.empty()) {
    // Every track one vote: the fused one stands for its kept partners and us.
    disagreeing_.push_back(fused);
    for (std::size_t i = 0; i < disagreeing_.size(); ++i) vote_weights_[i] = 1.0;
    vote_weights_[disagreeing_.size() - 1] = 1.0 + kept;
    fused =
        mixtureOf(disagreeing_.data(), vote_weights_.data(), static_cast<int>(disagreeing_.size()));
  }
  if (common > 0) shiftLateral(fused, normal, common);
  return true;
}

void RoadTracker::predictPositions(const TargetVector& x,
                                   Eigen::Ref<Eigen::Matrix2Xd> positions) const {
  if (!options_.predict_along_road || hypotheses_.empty() ||
      road_probability_ < options_.predict_on_road_probability) {
    predictTargetPositions(x, off_road_.transition(), positions);
    return;
  }
  // The fused estimate on the road: on the likeliest hypothesis lanes (prediction_lanes of them),
  // weighted by the hypotheses and by how well the lane explains the estimate. Committing to the
  // likeliest lane alone predicted the wrong branch whenever the car was in a junction whose way
  // out the filter had not yet settled (docs/contract.md, tracking.prediction_lanes).
  const Eigen::Vector2d p = positionOf(x);
  const Eigen::Vector2d v = velocityOf(x);
  const Eigen::Vector2d a(x(kPosX + 2), x(kPosY + 2));
  // Per lane: the log of its summed score, and its best-scoring hypothesis (whose road history
  // and models the start takes) with the estimate's projection onto the lane.
  struct LaneScore {
    int lane, hypothesis;
    double log_sum, best;
    LaneMatch match;
  };
  std::array<LaneScore, RoadHypotheses::kCapacity> lanes;
  int n_lanes = 0;
  for (int i = 0; i < hypotheses_.size(); ++i) {
    const RoadHypothesis& h = hypotheses_[i];
    const LaneMatch m = map_->project(h.lane, p);
    const double across = lateralVariance(h.lane) + 25.0;
    const double score =
        std::log(std::max(h.weight, 1e-300)) - 0.5 * m.distance * m.distance / across;
    int at = 0;
    while (at < n_lanes && lanes[at].lane != h.lane) ++at;
    if (at == n_lanes) {
      lanes[n_lanes++] = {h.lane, i, score, score, m};
      continue;
    }
    LaneScore& l = lanes[at];
    l.log_sum = logSumExp(l.log_sum, score);
    if (score > l.best) l.best = score, l.hypothesis = i, l.match = m;
  }
  const int count =
      std::min({n_lanes, std::max(1, options_.prediction_lanes), kMaxPredictionStarts});
  std::partial_sort(lanes.begin(), lanes.begin() + count, lanes.begin() + n_lanes,
                    [](const LaneScore& l, const LaneScore& r) { return l.log_sum > r.log_sum; });
  std::array<RoadPredictionStart, kMaxPredictionStarts> starts;
  for (int k = 0; k < count; ++k) {
    const RoadHypothesis& h = hypotheses_[lanes[k].hypothesis];
    LaneMatch m = lanes[k].match;
    // The projection stops at the lane's ends; an estimate beyond them (past a dead end, or not
    // yet split) lies on the straight extension that pointAt() and the hypotheses use.
    const RoadLane& lane = map_->lane(h.lane);
    if (m.s >= lane.length_m)
      m.s += (p - lane.points.back()).dot(map_->pointAt(h.lane, lane.length_m).tangent);
    else if (m.s <= 0)
      m.s += (p - lane.points.front()).dot(map_->pointAt(h.lane, 0).tangent);
    const LanePose pose = map_->pointAt(h.lane, m.s);
    RoadPredictionStart& start = starts[k];
    start.lane = h.lane;
    start.from_road = h.from_road;
    start.s = m.s;
    start.v = v.dot(pose.tangent);
    start.a = a.dot(pose.tangent);
    start.offset = p - pose.position;
    start.stopped = h.probability[kStopped] > 0.5;
    start.free_flow = h.probability[kFreeFlow];
    start.t_s = chaseTime();
    start.weight = std::exp(lanes[k].log_sum - lanes[0].log_sum);
    start.speed_factor = speed_factor_;
  }
  predictAlongRoad(*map_, hypotheses_, signals_.get(), starts.data(), count, prediction_,
                   positions);
}

}  // namespace standoff::tracking
