#pragma once
// Road-map-assisted target tracker (after Oh, Kim & Tsourdos, IEEE TAES 2015, and the
// variable-structure IMM of Kirubarajan & Bar-Shalom), behind the TargetTracker seam.
//
// Model. Two top-level modes, mixed as an IMM with per-period transition probabilities:
//  - road (probability mu_road): a set of hypotheses (road_hypotheses.h), each a lane and an
//    along-road state (s, v, a), itself an IMM of three moving models (Singer along the lane,
//    quiet cruise_sigma_a and lively manoeuvre_sigma_a; free flow, which speeds up towards the
//    lane's limit) and a stopped model (s constant, v = a = 0), with the p_* switch
//    probabilities below (moving -> stopped only when the speed is nearly zero,
//    road_hypothesis.h; stopped -> manoeuvre or free flow with the pull-away acceleration).
//    Hypotheses split at lane ends into the successor lanes (weight shared by the turn prior,
//    turn_prior.h; a braking one entering a junction also leaves a share stopped at the line,
//    p_stop_at_line), merge when on the same lane within merge_distance_m, and are pruned to
//    max_hypotheses. Their weights follow the radar likelihoods; the moving models' prior is
//    truncated to v >= 0 (cars drive with the lane), which removes the hypotheses on the opposite
//    lane once the speed is known.
//  - off-road: the paper's Singer EKF in the plane (parking lots, map errors, cars that leave
//    the mapped roads), transitions p_road_to_off / p_off_to_road.
// Interaction: before each step the off-road EKF is reset to the mixture of its estimate and the
// road mixture's moments, and each hypothesis takes the off-road estimate projected onto its
// lane, both with the IMM's mixing weights. The hypotheses are re-seeded from the off-road
// estimate (the lanes within 3 sigma + 10 m, at most candidate_radius_m, at the projected s, v, a)
// when none is left, or when mu_road is below reseed_road_probability and the lane nearest the
// off-road estimate carries no hypothesis. Lane changes: every period each hypothesis hands
// p_lane_change of its weight to each neighbouring lane of the same direction (a new hypothesis
// at the same place when that lane carries none). The track starts like the EKF, from the first
// return, and snaps to the candidate lanes at once (mu_road = 0.5).
// Lateral offset: not state; uniform over the lane, variance width^2 / 12 + map_sigma_m^2, added
// to the measurement noise and to the Cartesian track's covariance across the lane.
// Prediction (road_prediction.h): the fused estimate projected onto the likeliest hypothesis
// lanes near it (a mixture weighted by the hypotheses), carried along the lanes as a mixture over
// the branches at the junctions ahead, speeds capped by the lane limits, a stopped car staying;
// where the lights' programs are known (road_signals.h) a car waits at red and a stopped one pulls
// away at green; the Singer prediction off the road. Output: localTrack() is the mixture's moments
// as the 6-state Cartesian Track, so the existing two-track fusion and covariance intersection fuse
// it. The lateral error is common to all UAVs watching the same car, so fuse() takes it out of the
// tracks before fusing and adds it back once. A partner track that disagrees with ours beyond
// a 99.99 % chi-square gate (another lane or branch) is not fused: the result is the mixture of the
// fused track and the disagreeing ones.
//
// step(), fuse() and predictPositions() allocate nothing.
#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tracking/ekf.h"
#include "tracking/road_hypotheses.h"
#include "tracking/road_map.h"
#include "tracking/road_prediction.h"
#include "tracking/road_signals.h"
#include "tracking/target_tracker.h"

namespace standoff::tracking {

struct RoadTrackerOptions {
  // The off-road Singer mode (and the filter period Ts, shared by the road models).
  EkfOptions off_road;
  // Along-road Singer models of the two moving modes: manoeuvre rate [1/s] and acceleration
  // sigmas [m/s^2] of steady driving and of manoeuvres (cars accelerate at ~2.6 and brake at
  // ~4.5 m/s^2 in SUMO).
  double along_alpha = 0.5;
  double cruise_sigma_a = 0.3;
  double manoeuvre_sigma_a = 2.0;
  // Stopped mode: creep of the arc position per period [m].
  double stopped_creep_sigma_m = 0.05;
  // Mode transition probabilities per filter period.
  double p_cruise_to_manoeuvre = 0.01;
  double p_manoeuvre_to_cruise = 0.2;
  double p_move_to_stop = 0.03;
  double p_stop_to_move = 0.05;
  // A stopped car can only start forwards: the manoeuvre model takes the stopped model over
  // with this acceleration and spread [m/s^2] (road_hypothesis.h). SUMO's cars leave a queue at
  // ~2.2 m/s^2 (0 to 11 m/s in 5 s; accel 2.6 at most). Measured with 2.2 instead of 1.5 (and
  // p_stop_to_move_at_green 0.5 instead of 0.3), 10 routes x 420 s on five networks: fused RMSE
  // and the NMPC's standoff error lower on all five (bundled 3.81 -> 3.76 m, 3.59 -> 3.53 m).
  double pull_away_mean_mps2 = 2.2;
  double pull_away_sigma_mps2 = 1.0;
  // The free-flow model (road_hypothesis.h), in the filter and in the prediction.
  FreeFlowOptions free_flow;
  double p_road_to_off = 0.0002;
  double p_off_to_road = 0.05;
  // Map error across the lane [m], on top of the lane width's uniform spread.
  double map_sigma_m = 0.3;
  // Lanes further than this from the estimate are no candidates [m].
  double candidate_radius_m = 60.0;
  int max_hypotheses = 12;            // <= RoadHypotheses::kCapacity
  double min_relative_weight = 1e-4;  // pruned below this times the heaviest
  double merge_distance_m = 1.0;
  // Lane changes per filter period onto each neighbouring lane of the same direction. The
  // radar cannot tell lanes 3 m apart, so without them the hypothesis of the lane the car
  // changed to (or never left) fades out for good, and the mixture is sure of a lane the car
  // is not on: its lateral error then dwarfs the lane's width, and at the junction the car
  // takes the branches of the wrong lane.
  double p_lane_change = 0.02;
  // The share of a braking hypothesis crossing a lane's end into a junction that stays stopped
  // at the line (road_hypotheses.h): a braking car's filter lags and would carry it over.
  double p_stop_at_line = 0.5;
  // The turn prior (turn_prior.h) that shares a hypothesis's weight among the successors of
  // its lane when it splits, and the prediction's branches before a split.
  double turn_sigma_rad = kDefaultTurnSigmaRad;
  // With the lights known (road_signals.h), a stopped car in front of one starts moving with
  // these probabilities per period instead of p_stop_to_move: at red (or yellow) hardly ever,
  // at green once the queue in front of it moves (its start wave runs back from the line at
  // start_wave_mps). Without them the filter lags every pull-away by seconds: the stopped model
  // explains the returns until the car is metres away.
  double p_stop_to_move_at_red = 0.002;
  double p_stop_to_move_at_green = 0.5;
  double start_wave_mps = 5.0;
  double reseed_road_probability = 0.2;
  // The mode probability at which predictions follow the road instead of the Singer model.
  double predict_on_road_probability = 0.5;
  // false: predictions are the Singer model's from the fused (road-constrained) estimate, never
  // along the lanes (the scenario's tracking.prediction).
  bool predict_along_road = true;
  // The prediction starts from the fused estimate on this many hypothesis lanes at most (1 to
  // kMaxPredictionStarts), weighted by the hypotheses and by their distance from the estimate;
  // 1: the likeliest lane only. Measured 1 -> 4 (docs/contract.md, tracking.prediction_lanes),
  // 10 routes x 420 s on five networks: the 8 s prediction 3-8 % lower on every one; committing
  // to one lane predicted the wrong way out of a junction whose branch the filter had not settled.
  int prediction_lanes = 4;
  // The prediction brakes before a junction for the way out it takes: down to a turn's limit,
  // and on a link without the right of way to the speed SUMO's drivers approach one at
  // (RoadPredictionOptions::junction_approach; docs/contract.md, tracking.junction_approach).
  bool junction_approach = true;
  // Learn the car's speed factor (its cruising speed over the lanes' limits; SUMO draws one per
  // car, ~N(1, 0.1), and drives it at limit x factor on every lane) from the returns, and speed
  // the free-flow model and the prediction's free drivers and pull-aways up to that instead of
  // up to the limits. The prior (1) weighs as much as speed_factor_prior_s of cruising; later
  // cruising counts with a memory of speed_factor_memory_s. Measured (docs/contract.md,
  // tracking.learn_speed_factor), 10 routes x 420 s on five networks: fused RMSE, 8 s
  // prediction and both laws' standoff errors lower on every network.
  bool learn_speed_factor = true;
  double speed_factor_prior_s = 10.0;
  double speed_factor_memory_s = 60.0;
  // Hypotheses the returns put more than this before the start of their lane go back onto the
  // lane they came from (RoadHypotheses::foldBackBeforeLaneStarts); 0: never (the behaviour
  // before the option existed). 15 m measured neutral in still air and fixes a track left in a
  // junction after an occluded wait (docs/contract.md, tracking.fold_back_m).
  double fold_back_margin_m = 15.0;
  // A hypothesis leaving a junction onto a lane below its limit takes at least this probability
  // of the free-flow model (RoadHypotheses::splitAtLaneEnds).
  double exit_free_flow = 0.0;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

class RoadTracker : public TargetTracker {
 public:
  // Throws std::invalid_argument when the options are invalid or the map is null. signals (may
  // be null) are the map's traffic lights (road_signals.h); step() is then called once per
  // period from chase time 0, the clock they are read on.
  RoadTracker(std::shared_ptr<const RoadMap> map, const RoadTrackerOptions& options,
              int max_partners, std::shared_ptr<const RoadSignals> signals = nullptr);

  bool step(const std::optional<Measurement>& z, const Eigen::Vector2d& uav_pos,
            const Eigen::Matrix2d& R) override;
  bool hasTrack() const override { return off_road_.initialised(); }
  Track localTrack() const override { return local_track_; }
  void clearPartners() override { partners_.clear(); }
  void addPartner(const Track& track, int age_steps) override;
  bool fuse(Track& fused) const override;
  void predictPositions(const TargetVector& x,
                        Eigen::Ref<Eigen::Matrix2Xd> positions) const override;

  double roadProbability() const { return road_probability_; }
  // The learnt speed factor (1 until the car has been seen cruising, or without learning).
  double speedFactor() const { return speed_factor_; }
  const RoadHypotheses& hypotheses() const { return hypotheses_; }
  const RoadMap& map() const { return *map_; }

 private:
  void mixIntoOffRoad();
  void mixIntoRoad(double prior_road);
  bool nearestLaneIsHypothesised() const;
  void changeLanes();
  void seedFromOffRoad();
  void updateMoments();
  void learnSpeedFactor();
  double lateralVariance(int lane) const;
  // The stopped-to-moving probability of h this period by the light in front of it; -1 for the
  // models' default (no light known).
  double stopToMoveProbability(const RoadHypothesis& h) const;
  // Chase time of the current period: step() is called once per period from time 0.
  double chaseTime() const {
    return static_cast<double>(std::max(0LL, steps_ - 1)) * options_.off_road.Ts;
  }
  // The lane direction across which the common lateral error lies, and its variance (0 when
  // the track is not on the road).
  double commonLateral(Eigen::Vector2d& normal) const;

  std::shared_ptr<const RoadMap> map_;
  std::shared_ptr<const RoadSignals> signals_;
  RoadTrackerOptions options_;
  AlongModels along_;
  RoadPredictionOptions prediction_;
  Ekf off_road_;
  RoadHypotheses hypotheses_;
  double road_probability_ = 0;
  long long steps_ = 0;  // step() calls so far: the chase clock (chaseTime())
  double speed_factor_ = 1.0;
  double cruising_s_ = 0;  // time the car was seen cruising, for learnSpeedFactor()
  Track road_track_, local_track_;
  std::vector<Track> partners_;
  mutable std::vector<Track> fusion_scratch_;  // partners without the common lateral error
  mutable std::vector<Track> disagreeing_;     // partners on another lane or branch, and ours
  mutable std::vector<double> vote_weights_;
  std::array<LaneMatch, RoadHypotheses::kCapacity> matches_;
  std::array<Track, kRoadModels * RoadHypotheses::kCapacity> components_;
  std::array<double, kRoadModels * RoadHypotheses::kCapacity> component_weights_;
  std::array<double, RoadHypotheses::kCapacity> changed_weights_;
};

}  // namespace standoff::tracking
