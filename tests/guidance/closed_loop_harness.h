#pragma once
// A small closed-loop simulation without SUMO, for tests and for choosing the NMPC defaults:
// a synthetic target (straight, turns, stop-and-go between 0 and 14 m/s) known perfectly and
// predicted at constant velocity, n UAVs exchanging (state, previous plan) each step, the
// commands held over Ts and flown by the RK4 truth, saturated when the limits are hard.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "guidance/lvfg.h"
#include "guidance/nmpc_options.h"
#include "guidance/nmpc_problem.h"
#include "guidance/prediction_model.h"

namespace standoff::guidance::sim {

enum class Law { Nmpc, Lvfg };
enum class TargetDrive {
  Mixed,       // straight, turns, stop-and-go between 0 and 14 m/s, a 200 s lap
  Stationary,  // parked at the origin
  Braking,     // straight at 17 m/s, then braking at 4 m/s^2 to a dead stop at brake_at_s
};

struct TargetSample {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

// Target truth sampled finely once; at(t) interpolates linearly.
class SyntheticTarget {
 public:
  SyntheticTarget(TargetDrive drive, double duration_s, double brake_at_s = 150.0);
  TargetSample at(double t) const;

 private:
  double dt_ = 0.05;
  std::vector<TargetSample> samples_;
};

struct ClosedLoopConfig {
  Law law = Law::Nmpc;
  NmpcOptions nmpc;  // default scenario
  LvfgOptions lvfg;
  bool hard_limits = true;  // the aircraft saturates; also sets nmpc.hard_limits
  int n_uavs = 2;
  double duration_s = 400.0;
  double warmup_s = 120.0;
  int substeps = 10;  // RK4 substeps per Ts for the truth
  TargetDrive drive = TargetDrive::Mixed;
  double brake_at_s = 150.0;        // Braking: when the car starts to brake
  double initial_radius_m = 750.0;  // UAVs start off the circle and badly phased
  // Target estimate = truth + first-order Gauss-Markov errors (a stand-in for the fused EKF
  // track: the co-simulation measured ~10 m RMSE). Zero sigmas: perfect knowledge.
  double estimate_position_sigma_m = 0.0;
  double estimate_velocity_sigma_mps = 0.0;
  double estimate_correlation_s = 5.0;
  unsigned seed = 1;  // initial phases and estimate errors
  // A steady wind the aircraft fly in (m/s, x east, y north). With compensation the laws are
  // told it exactly (the NMPC predicts the drift, LVFG flies the field in the air mass's frame,
  // as cosim does with each aircraft's estimate); without, they plan for still air.
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();
  bool wind_compensation = true;
  // Optional: sees every step (time, true target, UAV states, applied commands).
  std::function<void(double, const TargetSample&, const std::vector<UavState>&,
                     const std::vector<Control>&)>
      observer;
  // Optional: sees every NMPC solve's input just before it runs (UAV index, the problem, the
  // shifted warm start), e.g. to collect representative problems for a benchmark.
  std::function<void(int, const NmpcProblem&, const ControlSequence&)> before_solve;
};

struct ClosedLoopResult {
  double mean_standoff_error_m = 0.0;  // | |p - p_t| - rd |, after warm-up, pooled over UAVs
  double max_standoff_error_m = 0.0;   // after warm-up
  double mean_phase_error_deg = 0.0;   // mean |gap - 2 pi / n| over neighbour gaps
  double min_separation_m = 1e30;      // whole run
  double limit_violation_frac = 0.0;   // law's own command outside the box
  double max_applied_excess = 0.0;     // how far an applied command left the box (0 when hard)
  double mean_solve_us = 0.0;
  int not_converged = 0;  // NMPC solves ending in MaxIterations or StepTooSmall
  int steps = 0;
};

ClosedLoopResult runClosedLoop(const ClosedLoopConfig& config);

}  // namespace standoff::guidance::sim
