#pragma once
// One UAV of the team: its own radar, EKF, fusion and guidance. It knows its partners only
// through the messages the link delivered (the paper's decentralised structure, Fig. 2).
// Everything decide() works in is sized at construction for the team and the horizon: a control
// step does not touch the heap.
#include <memory>
#include <optional>
#include <vector>

#include "cosim/agent_config.h"
#include "cosim/guidance_law.h"
#include "cosim/link.h"
#include "cosim/team_view.h"
#include "guidance/uav_model.h"
#include "tracking/radar.h"
#include "tracking/target_tracker.h"

namespace standoff::cosim {

// What the agent decided this step, for the recorder and the metrics.
struct AgentDecision {
  guidance::Control command{0, 0};  // the law's own command, before the aircraft saturates it
  guidance::Control flown{0, 0};    // what the aircraft flies over the next Ts
  double solve_us = 0;              // wall time of the guidance computation
  int iterations = 0;
  // The guidance solver's verdict this step. LVFG, and the nominal orbit flown before any
  // estimate exists, have no solver to fail: Converged.
  guidance::SolveStatus status = guidance::SolveStatus::Converged;
  bool has_estimate = false;
  tracking::Track fused;  // the track the guidance used

  bool converged() const { return status == guidance::SolveStatus::Converged; }
};

class UavAgent {
 public:
  UavAgent(const AgentConfig& config, const guidance::UavState& initial, uint64_t radar_seed);

  // Radar sample of the true target and the estimator's cycle (predict, then update if detected).
  void sense(const Eigen::Vector2d& target_true);
  // What this agent sends at `step` (its state, its last plan, its local track), into `out`; no
  // allocation once out's plan has the horizon's size.
  void writeMessage(int step, AgentMessage& out) const;
  // Keeps the newest message of each partner (and so learns who is still alive).
  void receive(const std::vector<const AgentMessage*>& messages);
  // Fusion, prediction over the horizon and the guidance law.
  AgentDecision decide(int step);
  // Flies the decided command over one control period.
  void fly(const guidance::Control& flown);

  const guidance::UavState& state() const { return state_; }
  // The target estimator (local track, fusion, prediction) as decide() uses it.
  const tracking::TargetTracker& tracker() const { return *tracker_; }
  bool measuredThisStep() const { return measured_; }
  std::optional<double> lastRange() const { return last_range_; }
  int id() const { return config_.id; }
  // The team as this agent saw it at its last decide().
  const TeamView& teamView() const { return view_; }

 private:
  // A partner this agent has a message of and still takes as alive.
  bool heard(int slot) const;

  AgentConfig config_;
  guidance::UavState state_;
  tracking::Radar radar_;
  // The estimator config.tracker names, from the registry (cosim/tracker_registry.h).
  std::unique_ptr<tracking::TargetTracker> tracker_;
  std::unique_ptr<GuidanceLaw> law_;
  std::vector<AgentMessage> latest_;  // by sender, the newest message; valid where has_latest_
  std::vector<char> has_latest_;
  TeamView view_;
  bool measured_ = false;
  std::optional<double> last_range_;
  // Workspace of decide(), sized once.
  std::vector<const AgentMessage*> heard_;  // by slot: latest_ of a heard partner, else nullptr
  guidance::PositionSequence target_positions_;
};

}  // namespace standoff::cosim
