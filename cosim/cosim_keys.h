#pragma once
// The scenario sections the co-simulation itself reads (control, tracking, fault, traffic), each
// with its keys declared once (options/option_keys.h). control.Ts is the one control period of a
// run: every module's own period (EkfOptions::Ts, NmpcOptions::ts, MetricsOptions::Ts) is set from
// it.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cosim/tracker_model.h"
#include "options/option_keys.h"

namespace standoff::cosim {

// Timing.
struct ControlSection {
  static constexpr const char* kSection = "control";
  double Ts = 0.5;           // control and radar period, s (Table 1)
  double sumo_step_s = 0.1;  // SUMO step length, s
  double warmup_s = 60;      // metrics ignore control steps with t < warmup_s

  static const std::vector<options::Key<ControlSection>>& keys() {
    using S = ControlSection;
    static const std::vector<options::Key<S>> k = {
        {"Ts", &S::Ts, options::leftOpen(0, 10), "control and radar period, s"},
        {"sumo_step_s", &S::sumo_step_s, options::leftOpen(0, 1),
         "SUMO step, s; a whole number of milliseconds (SUMO's clock resolution)"},
        {"warmup_s", &S::warmup_s, options::atLeast(0), "metrics start at t >= warmup_s"},
    };
    return k;
  }
  // SUMO 1.15 keeps time as integer milliseconds and rounds --step-length to them, so a step
  // that is not a whole number of ms would make SUMO's clock and ours drift apart. With both the
  // step and Ts whole ms, Ts / step is an exact integer and every clock is an integer step count.
  void validate() const {
    options::checkRanges(*this);
    const double step_ms = sumo_step_s * 1000.0;
    if (std::fabs(step_ms - std::round(step_ms)) > 1e-6 * std::max(1.0, step_ms) ||
        std::round(step_ms) < 1)
      throw options::OptionError("'control.sumo_step_s' = " + options::formatNumber(sumo_step_s) +
                                 " is not a whole number of milliseconds (SUMO's time resolution)");
    const double ts_ms = Ts * 1000.0;
    if (std::fabs(ts_ms - std::round(ts_ms)) > 1e-6 * std::max(1.0, ts_ms) ||
        static_cast<long long>(std::round(ts_ms)) % static_cast<long long>(std::round(step_ms)) !=
            0)
      throw options::OptionError("'control.Ts' must be a whole multiple of control.sumo_step_s");
  }
};

// Which target estimator every UAV runs (cosim/tracker_registry.h).
struct TrackingSection {
  static constexpr const char* kSection = "tracking";
  // road (the default: it measured better than singer on every network tried, docs/contract.md)
  // needs the run's road network: a trajectory replay without --net tracks with singer (the run
  // says so on stderr and in summary.json). singer keeps the paper's estimator exactly.
  TrackerModel model = TrackerModel::Road;
  // road (the default) carries the estimate along the lanes. singer gave the NMPC a lower mean
  // standoff error on four of five networks but a 120 m excursion on the fifth
  // (docs/contract.md): not yet a better default.
  TrackerPrediction prediction = TrackerPrediction::Road;
  // true: the road prediction knows the fixed-time traffic lights' programs as SUMO runs them
  // (tracking/road_signals.h): a car waits at red, a stopped one pulls away at green.
  bool signals = true;
  // The road tracker moves a hypothesis the returns put this far before its lane's start back
  // onto the lane it came from (0: never). Measured (15 m) in batches of 10 routes x 420 s on
  // five networks: it fixes a track that stayed in a junction while the car turned away after
  // an occluded wait (queue grid with occlusion: fused RMSE 7.25 -> 5.90 m, NEES 4.60 -> 2.26),
  // neutral within +-0.1 m elsewhere. 15 m by default since the road tracker's pull-away
  // measured better (the synthetic light test that had it 3 % worse now agrees).
  double fold_back_m = 15;
  // The weight of the network's fastest routes in the road tracker's junction prior
  // (tracking/route_turns.h); 0: the heading-change prior alone (the behaviour before the key).
  // Measured in batches of 10 routes x 420 s on five networks (docs/contract.md), 0 / 0.5 /
  // 0.8 / 0.95: the 8 s prediction falls with the weight on every network (bundled 31.3 / 29.6
  // / 28.5 / 28.3 m); 0.95 is worse than 0.8 on the irregular town, and the heading share keeps
  // the branches a car whose route ends may take.
  double route_turns = 0.8;
  // The route turn shares also by the road the car came from (tracking/route_turns.h).
  bool route_history = true;
  // A road hypothesis leaving a junction below its exit lane's limit takes at least this
  // probability of the free-flow model (tracking/road_hypotheses.h). Measured 0 / 0.3 / 0.6
  // (docs/contract.md): with 0.6 the fused RMSE and the NMPC's standoff error are lower on all
  // five networks.
  double exit_free_flow = 0.6;
  // The road prediction starts on this many of the road tracker's hypothesis lanes at most, as a
  // mixture (tracking/road_tracker.h); 1: the likeliest lane only. Measured 1 / 4 in batches of
  // 10 routes x 420 s on five networks (docs/contract.md): the 8 s prediction is 3-8 % lower on
  // every network with 4 (queue grid 31.9 -> 29.8 m).
  int prediction_lanes = 4;
  // The road tracker learns the car's speed factor, its cruising speed over the lanes' limits
  // (tracking/road_tracker.h). Measured false / true in batches of 10 routes x 420 s on five
  // networks (docs/contract.md): fused RMSE, 8 s prediction and both laws' standoff errors
  // lower on every network (bundled fused 3.80 -> 3.54 m, 8 s 26.2 -> 24.9 m).
  bool learn_speed_factor = true;
  // The road prediction brakes before a junction for the way out it takes (a turn's limit; a
  // link without the right of way as SUMO's drivers approach one; a stop sign)
  // (tracking/road_prediction.h).
  bool junction_approach = true;

  static const std::vector<options::Key<TrackingSection>>& keys() {
    using S = TrackingSection;
    static const std::vector<options::Key<S>> k = {
        {"model", &S::model,
         "singer: the paper's EKF on the Singer model; road: road-constrained IMM on the "
         "network's lanes (needs a network; singer without one)"},
        {"prediction", &S::prediction,
         "the road tracker's prediction of the car (guidance, prediction metrics): road: along "
         "the lanes through junctions; singer: the Singer model from the road-constrained "
         "estimate"},
        {"signals", &S::signals,
         "the road prediction knows the fixed-time traffic lights' programs (a car waits at red "
         "and pulls away at green); false: every junction is passed as if it had no light"},
        {"fold_back_m", &S::fold_back_m, options::closed(0, 1000),
         "a road hypothesis the returns put this far before its lane's start goes back onto the "
         "lane it came from, m (0: never)"},
        {"route_turns", &S::route_turns, options::closed(0, 1),
         "the weight of the network's fastest routes in the road tracker's prior of which way "
         "a car leaves a junction (0: by the heading change alone)"},
        {"route_history", &S::route_history,
         "the fastest routes' turn shares also depend on the road the car came from (false: on "
         "the road it is on only)"},
        {"exit_free_flow", &S::exit_free_flow, options::closed(0, 1),
         "the least probability of the road tracker's free-flow model (speeding up towards the "
         "limit) for a car leaving a junction below its exit lane's limit"},
        {"prediction_lanes", &S::prediction_lanes, options::closed(1, 8),
         "the road prediction is a mixture over at most this many of the lanes the road tracker "
         "holds the car may be on (1: the likeliest lane only)"},
        {"learn_speed_factor", &S::learn_speed_factor,
         "the road tracker learns the car's cruising speed over the lanes' limits (SUMO's "
         "speedFactor); its free-flow model and its prediction speed the car up to that instead "
         "of to the limits"},
        {"junction_approach", &S::junction_approach,
         "the road prediction brakes before a junction for the way out it takes: to a turn's "
         "limit, on a link without the right of way to the speed SUMO's drivers approach one "
         "at, to a stop at a stop sign (false: it slows only once in the turn)"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// Fault: one UAV is lost (stops flying and transmitting) at a chase time.
struct FaultSection {
  static constexpr const char* kSection = "fault";
  int uav = -1;     // slot index; -1 = no fault
  double at_s = 0;  // seconds since the target departed (the time base of the metrics)

  static const std::vector<options::Key<FaultSection>>& keys() {
    using S = FaultSection;
    static const std::vector<options::Key<S>> k = {
        {"uav", &S::uav, options::closed(-1, 15), "slot lost; -1 = none"},
        {"at_s", &S::at_s, options::atLeast(0),
         "s since the target departed; after the run's end: never"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// Traffic.
struct TrafficSection {
  static constexpr const char* kSection = "traffic";
  double period_s = 2.0;             // one background trip every period (randomTrips -p)
  double warmup_s = 120;             // SUMO runs this long before the target departs
  double target_min_route_m = 2000;  // a random target's first route is at least this long
  bool target_continuous = true;     // a random target gets new destinations until the end
  double time_to_teleport_s = 300;   // SUMO --time-to-teleport

  static const std::vector<options::Key<TrafficSection>>& keys() {
    using S = TrafficSection;
    using options::closed;
    static const std::vector<options::Key<S>> k = {
        {"period_s", &S::period_s, options::atLeast(0),
         "0 = no background traffic; at most 1e6 trips per run"},
        // Upper bounds: SUMO steps through the whole warm-up, and the teleport time is passed to
        // SUMO as an int; neither may be unbounded.
        {"warmup_s", &S::warmup_s, closed(0, 1e6), "s, at most 1e6"},
        {"target_min_route_m", &S::target_min_route_m, closed(0, 1e6),
         "a random target's first route is at least this long, m"},
        {"target_continuous", &S::target_continuous,
         "a random target gets new destinations until the run ends"},
        {"time_to_teleport_s", &S::time_to_teleport_s, closed(-1, 1e6), "-1 = never teleport"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

}  // namespace standoff::cosim
