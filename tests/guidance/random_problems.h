#pragma once
// Random NMPC problems for the gradient and optimality tests: a UAV near the standoff circle,
// a constant-velocity target, and partners spread around the circle; the PenaltiesActive kind
// pushes the controls beyond the limits and puts a partner inside the collision radius.
#include <cmath>
#include <random>

#include "guidance/angles.h"
#include "guidance/nmpc_objective.h"
#include "guidance/nmpc_options.h"
#include "guidance/nmpc_problem.h"
#include "guidance/prediction_model.h"

namespace standoff::guidance {

enum class RandomProblemKind { NearOrbit, PenaltiesActive };

struct RandomProblem {
  NmpcProblem problem;
  ControlSequence controls;  // a warm start / evaluation point
};

inline RandomProblem makeRandomProblem(const NmpcOptions& options, RandomProblemKind kind,
                                       int n_uavs, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = options.horizon;
  const PredictionModel model = PredictionModel::fromOptions(options);
  RandomProblem rp;

  const Eigen::Vector2d target0(100.0 * unit(rng), 100.0 * unit(rng));
  const Eigen::Vector2d target_velocity(10.0 * unit(rng), 10.0 * unit(rng));
  rp.problem.target_positions.resize(2, n + 1);
  for (int k = 0; k <= n; ++k) {
    rp.problem.target_positions.col(k) = target0 + k * options.ts * target_velocity;
  }
  const double theta = kPi * unit(rng);
  const double radius = options.rd + 150.0 * unit(rng);
  UavState& x0 = rp.problem.x0;
  x0 << target0.x() + radius * std::cos(theta), target0.y() + radius * std::sin(theta),
      theta + kPi / 2 + 0.5 * unit(rng), options.v0 + 5.0 * unit(rng), 0.1 * unit(rng);

  rp.controls.resize(2, n);
  const bool penalties = kind == RandomProblemKind::PenaltiesActive;
  for (int k = 0; k < n; ++k) {
    const double v_span = penalties ? 1.6 * options.vmax : 0.8 * options.vmax;
    const double w_span = penalties ? 1.6 * options.wmax : 0.8 * options.wmax;
    rp.controls(0, k) = options.v0 + v_span * unit(rng);
    rp.controls(1, k) = w_span * unit(rng);
  }
  PositionSequence own;
  predictPositions(x0, rp.controls, n, model, own);

  for (int p = 1; p < n_uavs; ++p) {
    PartnerPrediction partner;
    partner.positions.resize(2, n + 1);
    const double offset = kTwoPi * p / n_uavs;
    if (penalties && p == 1) {
      // Close enough that the collision penalty is active at several steps.
      const Eigen::Vector2d shift(20.0 * unit(rng), 20.0 * unit(rng));
      for (int k = 0; k <= n; ++k) {
        partner.positions.col(k) =
            own.col(k) + shift + Eigen::Vector2d(3.0 * unit(rng), 3.0 * unit(rng));
      }
    } else {
      const double phase = theta + offset + 0.4 * unit(rng);
      for (int k = 0; k <= n; ++k) {
        const double a = phase + 0.08 * k * options.ts;
        partner.positions.col(k) =
            rp.problem.target_positions.col(k) +
            (options.rd + 50.0 * unit(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a));
      }
    }
    if (n_uavs == 2) {
      partner.desired_phase_offset = kPi;
    } else if (p == 1) {
      partner.desired_phase_offset = kTwoPi / n_uavs;  // CCW neighbour
    } else if (p == n_uavs - 1) {
      partner.desired_phase_offset = -kTwoPi / n_uavs;  // CW neighbour
    } else {
      partner.keep_phase = false;
    }
    rp.problem.partners.push_back(partner);
  }
  return rp;
}

}  // namespace standoff::guidance
