#include "tests/guidance/closed_loop_harness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "guidance/angles.h"
#include "guidance/nmpc_controller.h"
#include "guidance/uav_model.h"

namespace standoff::guidance::sim {

namespace {

// Speed knots (t, v) and yaw-rate intervals of one 200 s lap of the Mixed drive.
struct Knot {
  double t, v;
};
constexpr Knot kSpeedKnots[] = {{0, 10},  {40, 10},  {55, 14},  {100, 14}, {115, 0},
                                {135, 0}, {150, 12}, {180, 12}, {190, 6},  {200, 10}};
struct Turn {
  double from, to, rate;
};
constexpr Turn kTurns[] = {{40, 55, 0.10}, {100, 110, -0.15}, {160, 175, 0.12}, {183, 190, -0.22}};
constexpr double kLap = 200.0;

double lapSpeed(double t) {
  const double s = std::fmod(t, kLap);
  for (size_t i = 0; i + 1 < std::size(kSpeedKnots); ++i) {
    const Knot a = kSpeedKnots[i], b = kSpeedKnots[i + 1];
    if (s <= b.t) return a.v + (b.v - a.v) * (s - a.t) / (b.t - a.t);
  }
  return kSpeedKnots[0].v;
}

double lapYawRate(double t) {
  const double s = std::fmod(t, kLap);
  for (const Turn& turn : kTurns) {
    if (s >= turn.from && s < turn.to) return turn.rate;
  }
  return 0.0;
}

double phaseOf(const Eigen::Vector2d& p, const Eigen::Vector2d& target) {
  return std::atan2(p.y() - target.y(), p.x() - target.x());
}

// Mean |gap - 2 pi / n| over the n gaps between consecutive phases (for n = 2 both gaps give
// | |wrap(theta_2 - theta_1)| - pi |).
double phaseError(std::vector<double> phases) {
  const int n = static_cast<int>(phases.size());
  for (double& p : phases) p = wrapToTwoPi(p);
  std::sort(phases.begin(), phases.end());
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const double gap = wrapToTwoPi(phases[(i + 1) % n] - phases[i]);
    total += std::abs((n == 1 ? 0.0 : gap) - kTwoPi / n);
  }
  return total / n;
}

double boxExcess(const Control& u, const AircraftLimits& limits) {
  return std::max({0.0, std::abs(u(0) - limits.v0) - limits.vmax,
                   (std::abs(u(1)) - limits.wmax) * limits.vmax / limits.wmax});
}

}  // namespace

// The Braking drive's speed: 17 m/s, then -4 m/s^2 from brake_at_s down to 0 (the excursion of
// issue 13: a car that stops dead while the UAVs orbit it).
double brakingSpeed(double t, double brake_at_s) {
  constexpr double kCruise = 17.0, kDeceleration = 4.0;
  return std::max(0.0, kCruise - kDeceleration * std::max(0.0, t - brake_at_s));
}

SyntheticTarget::SyntheticTarget(TargetDrive drive, double duration_s, double brake_at_s) {
  const int n = static_cast<int>(duration_s / dt_) + 2;
  samples_.resize(n);
  double heading = 0.3;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const double t = i * dt_;
    const double v = drive == TargetDrive::Stationary ? 0.0
                     : drive == TargetDrive::Braking  ? brakingSpeed(t, brake_at_s)
                                                      : lapSpeed(t);
    const double rate = drive == TargetDrive::Mixed ? lapYawRate(t) : 0.0;
    samples_[i].position = p;
    samples_[i].velocity = v * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    // Midpoint step of the unicycle.
    const double mid = heading + 0.5 * dt_ * rate;
    p += dt_ * v * Eigen::Vector2d(std::cos(mid), std::sin(mid));
    heading += dt_ * rate;
  }
}

TargetSample SyntheticTarget::at(double t) const {
  const double s = std::clamp(t / dt_, 0.0, static_cast<double>(samples_.size() - 2));
  const int i = static_cast<int>(s);
  const double f = s - i;
  TargetSample out;
  out.position = (1 - f) * samples_[i].position + f * samples_[i + 1].position;
  out.velocity = (1 - f) * samples_[i].velocity + f * samples_[i + 1].velocity;
  return out;
}

ClosedLoopResult runClosedLoop(const ClosedLoopConfig& config) {
  NmpcOptions nmpc_options = config.nmpc;
  nmpc_options.hard_limits = config.hard_limits;
  AircraftLimits limits = nmpc_options.limits();
  limits.hard = config.hard_limits;
  const UavDynamics dynamics = nmpc_options.dynamics();
  const double ts = nmpc_options.ts;
  const int n_uavs = config.n_uavs;
  const int horizon = nmpc_options.horizon;
  const Eigen::Vector2d known_wind =
      config.wind_compensation ? config.wind : Eigen::Vector2d::Zero().eval();
  const SyntheticTarget target(config.drive, config.duration_s + horizon * ts + 1.0,
                               config.brake_at_s);

  // Initial placement: off the circle, unequally spaced (all within a half circle), flying
  // roughly tangentially.
  std::mt19937 rng(config.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<UavState> states(n_uavs);
  const TargetSample t0 = target.at(0.0);
  const double theta0 = kTwoPi * uniform(rng);
  for (int i = 0; i < n_uavs; ++i) {
    const double theta = theta0 + i * (kPi / n_uavs) * (0.5 + 0.5 * uniform(rng));
    const double radius = config.initial_radius_m + 60.0 * i;
    states[i] << t0.position.x() + radius * std::cos(theta),
        t0.position.y() + radius * std::sin(theta), theta + kPi / 2 - 0.3, 40.0, 0.0;
  }

  std::vector<NmpcController> controllers;
  std::vector<ControlSequence> plans(n_uavs);
  std::vector<NmpcProblem> problems(n_uavs);
  if (config.law == Law::Nmpc) {
    for (int i = 0; i < n_uavs; ++i) {
      controllers.emplace_back(nmpc_options);
      controllers.back().initialGuess(plans[i]);
      // Ring order: (i + 1) is the CCW neighbour, (i - 1) the CW one.
      for (int j = 0; j < n_uavs; ++j) {
        if (j == i) continue;
        PartnerPrediction partner;
        if (n_uavs == 2) {
          partner.desired_phase_offset = kPi;
        } else if (j == (i + 1) % n_uavs) {
          partner.desired_phase_offset = kTwoPi / n_uavs;
        } else if (j == (i + n_uavs - 1) % n_uavs) {
          partner.desired_phase_offset = -kTwoPi / n_uavs;
        } else {
          partner.keep_phase = false;
        }
        problems[i].partners.push_back(partner);
      }
    }
  }

  ClosedLoopResult result;
  double standoff_sum = 0.0, phase_sum = 0.0, solve_us_sum = 0.0;
  long standoff_count = 0, phase_count = 0, command_count = 0, violations = 0, solves = 0;
  const int steps = static_cast<int>(config.duration_s / ts);
  std::vector<ControlSequence> messages(n_uavs);
  ControlSequence shifted;
  std::vector<Control> applied(n_uavs);

  // Gauss-Markov estimate errors, stationary from the start.
  const double keep = std::exp(-ts / config.estimate_correlation_s);
  const double fresh = std::sqrt(1.0 - keep * keep);
  Eigen::Vector2d position_error(gauss(rng), gauss(rng));
  Eigen::Vector2d velocity_error(gauss(rng), gauss(rng));

  for (int step = 0; step < steps; ++step) {
    const double t = step * ts;
    const TargetSample truth = target.at(t);
    TargetSample now = truth;  // what the UAVs believe
    now.position += config.estimate_position_sigma_m * position_error;
    now.velocity += config.estimate_velocity_sigma_mps * velocity_error;
    position_error = keep * position_error + fresh * Eigen::Vector2d(gauss(rng), gauss(rng));
    velocity_error = keep * velocity_error + fresh * Eigen::Vector2d(gauss(rng), gauss(rng));

    // Metrics at t.
    for (int i = 0; i < n_uavs; ++i) {
      for (int j = i + 1; j < n_uavs; ++j) {
        result.min_separation_m =
            std::min(result.min_separation_m, (states[i].head<2>() - states[j].head<2>()).norm());
      }
    }
    if (t >= config.warmup_s) {
      std::vector<double> phases;
      for (int i = 0; i < n_uavs; ++i) {
        const double error =
            std::abs((states[i].head<2>() - truth.position).norm() - nmpc_options.rd);
        standoff_sum += error;
        result.max_standoff_error_m = std::max(result.max_standoff_error_m, error);
        ++standoff_count;
        phases.push_back(phaseOf(states[i].head<2>(), truth.position));
      }
      if (n_uavs > 1) {
        phase_sum += phaseError(phases);
        ++phase_count;
      }
    }

    // Every UAV computes its command from the same snapshot (messages of this step).
    messages = plans;
    for (int i = 0; i < n_uavs; ++i) {
      Control command;
      const auto start = std::chrono::steady_clock::now();
      if (config.law == Law::Nmpc) {
        NmpcController& controller = controllers[i];
        NmpcProblem& problem = problems[i];
        problem.x0 = states[i];
        problem.wind = known_wind;
        problem.target_positions.resize(2, horizon + 1);
        for (int k = 0; k <= horizon; ++k) {
          problem.target_positions.col(k) = now.position + (k * ts) * now.velocity;
        }
        int p = 0;
        for (int j = 0; j < n_uavs; ++j) {
          if (j == i) continue;
          shifted = messages[j];
          if (step > 0) NmpcController::shiftWarmStart(shifted);
          controller.predictPartner(states[j], shifted, problem.partners[p++].positions,
                                    known_wind);
        }
        if (step > 0) NmpcController::shiftWarmStart(plans[i]);
        if (config.before_solve) config.before_solve(i, problem, plans[i]);
        const NmpcResult r = controller.solve(problem, plans[i]);
        if (r.status != SolveStatus::Converged) ++result.not_converged;
        command = plans[i].col(0);
      } else {
        const int ccw = (i + 1) % n_uavs;
        const double gap =
            n_uavs > 1 ? ccwPhaseGap(states[i].head<2>(), states[ccw].head<2>(), now.position)
                       : kPi;
        LvfgOptions lvfg = config.lvfg;
        lvfg.rd = nmpc_options.rd;
        lvfg.vd = nmpc_options.v0;
        const LvfgCommand c = lvfgCommand(states[i], now.position, now.velocity - known_wind, gap,
                                          kTwoPi / std::max(n_uavs, 2), lvfg, limits);
        command = c.commanded;
      }
      const auto stop = std::chrono::steady_clock::now();
      solve_us_sum += std::chrono::duration<double, std::micro>(stop - start).count();
      ++solves;
      ++command_count;
      if (!limits.within(command)) ++violations;
      applied[i] = limits.applied(command);
      result.max_applied_excess =
          std::max(result.max_applied_excess, boxExcess(applied[i], limits));
    }
    if (config.observer) config.observer(t, truth, states, applied);
    for (int i = 0; i < n_uavs; ++i) {
      states[i] = integrateTruth(states[i], applied[i], ts, config.substeps, dynamics, config.wind);
    }
  }
  result.steps = steps;
  result.mean_standoff_error_m = standoff_count ? standoff_sum / standoff_count : 0.0;
  result.mean_phase_error_deg = phase_count ? phase_sum / phase_count * 180.0 / kPi : 0.0;
  result.limit_violation_frac = command_count ? double(violations) / command_count : 0.0;
  result.mean_solve_us = solves ? solve_us_sum / solves : 0.0;
  return result;
}

}  // namespace standoff::guidance::sim
