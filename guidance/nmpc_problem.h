#pragma once
// What one NMPC solve needs from the outside world: own state, the predicted target and the
// predicted partners. The target and partner trajectories are fixed inputs (the paper's
// decentralised structure: each UAV optimises only its own controls).
#include <vector>

#include "guidance/angles.h"
#include "guidance/prediction_model.h"
#include "guidance/uav_model.h"

namespace standoff::guidance {

struct PartnerPrediction {
  PositionSequence positions;  // 2 x (N+1): the partner's predicted positions k = 0..N
  // Phase keeping: desired theta_partner - theta_own (CCW positive). With two UAVs, pi gives
  // exactly the paper's d~ = (r^T r_p + |r||r_p|) / rd^2. With n > 2, use +2pi/n for the CCW
  // neighbour and -2pi/n for the CW neighbour, and keep_phase = false for the others (they
  // still enter the collision penalty).
  bool keep_phase = true;
  double desired_phase_offset = kPi;
};

struct NmpcProblem {
  UavState x0 = UavState::Zero();     // own state now
  PositionSequence target_positions;  // 2 x (N+1): predicted target positions k = 0..N
  std::vector<PartnerPrediction> partners;
  // The wind the own aircraft is predicted to fly in, m/s (its estimate; zero in still air, the
  // paper's case): the mean wind, plus the gust of now decaying by gust_decay per step, so that
  // step k flies in wind + gust_decay^k gust.
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();
  Eigen::Vector2d gust = Eigen::Vector2d::Zero();
  double gust_decay = 0.0;
  // Multiplies the phase weights (pd, qd) of this solve: 1 is the options' weights.
  double phase_weight_scale = 1.0;
};

}  // namespace standoff::guidance
