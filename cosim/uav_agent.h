#pragma once
// One UAV of the team: its own radar, EKF, fusion and guidance. It knows its partners only
// through the messages the link delivered (the paper's decentralised structure, Fig. 2).
#include <memory>
#include <optional>
#include <vector>

#include "cosim/link.h"
#include "cosim/team_view.h"
#include "guidance/lvfg.h"
#include "guidance/nmpc_controller.h"
#include "guidance/uav_model.h"
#include "tracking/ekf.h"
#include "tracking/radar.h"

namespace standoff::cosim {

enum class Law { Nmpc, Lvfg };
const char* lawName(Law law);

struct AgentConfig {
  Law law = Law::Nmpc;
  int id = 0;  // slot number; slots are numbered counter-clockwise round the circle
  int team_size = 2;
  int timeout_steps = 6;  // a partner silent for more control steps is taken as lost
  double Ts = 0.5;
  tracking::EkfOptions ekf;
  tracking::RadarOptions radar;
  bool fusion = true;
  guidance::NmpcOptions nmpc;
  guidance::LvfgOptions lvfg;
  guidance::AircraftLimits limits;
  guidance::UavDynamics dynamics;
  int truth_substeps = 10;
};

// What the agent decided this step, for the recorder and the metrics.
struct AgentDecision {
  guidance::Control command{0, 0};  // the law's own command, before the aircraft saturates it
  guidance::Control flown{0, 0};    // what the aircraft flies over the next Ts
  double solve_us = 0;              // wall time of the guidance computation
  int iterations = 0;
  bool has_estimate = false;
  tracking::Track fused;  // the track the guidance used
};

class UavAgent {
 public:
  UavAgent(const AgentConfig& config, const guidance::UavState& initial, uint64_t radar_seed);

  // Radar sample of the true target and the EKF cycle (predict, then update if detected).
  void sense(const Eigen::Vector2d& target_true);
  // What this agent sends at `step`: its state, its last plan, its local track.
  AgentMessage message(int step) const;
  // Keeps the newest message of each partner (and so learns who is still alive).
  void receive(const std::vector<AgentMessage>& messages);
  // Fusion, prediction over the horizon and the guidance law.
  AgentDecision decide(int step);
  // Flies the decided command over one control period.
  void fly(const guidance::Control& flown);

  const guidance::UavState& state() const { return state_; }
  const tracking::Ekf& ekf() const { return ekf_; }
  bool measuredThisStep() const { return measured_; }
  std::optional<double> lastRange() const { return last_range_; }
  int id() const { return config_.id; }
  // The team as this agent saw it at its last decide().
  const TeamView& teamView() const { return view_; }

 private:
  // A partner this agent has a message of and still takes as alive.
  bool heard(int slot) const;
  tracking::Track partnerTrackNow(const AgentMessage& m, int step) const;
  void predictPartnerPositions(const AgentMessage& m, int step,
                               guidance::PositionSequence& out) const;
  AgentDecision decideNmpc(const tracking::Track& fused);
  AgentDecision decideLvfg(const tracking::Track& fused, int step);

  AgentConfig config_;
  guidance::UavState state_;
  tracking::Radar radar_;
  tracking::Ekf ekf_;
  std::unique_ptr<guidance::NmpcController> nmpc_;
  guidance::ControlSequence plan_;
  std::vector<std::optional<AgentMessage>> latest_;  // by sender
  TeamView view_;
  bool measured_ = false;
  std::optional<double> last_range_;
  int step_ = 0;
};

}  // namespace standoff::cosim
