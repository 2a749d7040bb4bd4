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
#include "guidance/wind_estimator.h"
#include "tracking/line_of_sight.h"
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

  // Radar sample of the true target and the estimator's cycle (predict, then update if detected);
  // `wind` is the true wind at the aircraft over the coming period: it flies in it (fly()), and
  // its navigation sees it as ground minus air velocity (windEstimate()).
  void sense(const Eigen::Vector2d& target_true,
             const Eigen::Vector2d& wind = Eigen::Vector2d::Zero());
  // What this agent sends at `step` (its state, its last plan, its local track), into `out`; no
  // allocation once out's plan has the horizon's size.
  void writeMessage(int step, AgentMessage& out) const;
  // Keeps the newest message of each partner (and so learns who is still alive).
  void receive(const std::vector<const AgentMessage*>& messages);
  // Fusion and the target's prediction over the horizon: what the law will see (lawInput()).
  void perceive(int step);
  // The guidance law, on what perceive() found at this step.
  AgentDecision decide(int step);
  // What the law sees at the step of the last perceive() (the chase's Python environment hands
  // it to a controller outside the loop); valid until the next sense().
  LawInput lawInput(int step) const;
  // Flies the decided command over one control period, in the wind of the last sense().
  void fly(const guidance::Control& flown);

  const guidance::UavState& state() const { return state_; }
  // The true wind at the aircraft over the current period, and its velocity over the ground.
  const Eigen::Vector2d& wind() const { return wind_; }
  Eigen::Vector2d groundVelocity() const { return guidance::groundVelocity(state_, wind_); }
  // What the aircraft makes of the wind (guidance/wind_estimator.h).
  const Eigen::Vector2d& windEstimate() const { return wind_estimator_.estimate(); }
  // The target estimator (local track, fusion, prediction) as decide() uses it.
  const tracking::TargetTracker& tracker() const { return *tracker_; }
  bool measuredThisStep() const { return measured_; }
  // A building stood in the line of sight of this step's look (radar.occlusion).
  bool blockedThisStep() const { return blocked_; }
  // The buildings that can hide the car from this aircraft (null: none), shared by the team.
  void setBuildings(std::shared_ptr<const tracking::BuildingMap> buildings) {
    buildings_ = std::move(buildings);
  }
  // The height of the point on the car the radar looks at, m.
  static constexpr double kCarHeightM = 1.5;
  // Whether perceive() found a fused track this step (what lawInput()'s track is worth).
  bool hasEstimate() const { return has_estimate_; }
  std::optional<double> lastRange() const {
    return last_measurement_ ? std::optional<double>(last_measurement_->range_m) : std::nullopt;
  }
  // The radar's return of this step, if the car was detected.
  const std::optional<tracking::Measurement>& lastMeasurement() const { return last_measurement_; }
  int id() const { return config_.id; }
  // The team as this agent saw it at its last decide().
  const TeamView& teamView() const { return view_; }

 private:
  // A partner this agent has a message of and still takes as alive.
  bool heard(int slot) const;

  AgentConfig config_;
  guidance::UavState state_;
  Eigen::Vector2d wind_ = Eigen::Vector2d::Zero();
  guidance::WindEstimator wind_estimator_;
  guidance::WindKnowledge law_wind_;  // what the law is told (LawInput::wind)
  tracking::Radar radar_;
  // The estimator config.tracker names, from the registry (cosim/tracker_registry.h).
  std::unique_ptr<tracking::TargetTracker> tracker_;
  std::unique_ptr<GuidanceLaw> law_;
  std::vector<AgentMessage> latest_;  // by sender, the newest message; valid where has_latest_
  std::vector<char> has_latest_;
  TeamView view_;
  bool measured_ = false;
  bool blocked_ = false;
  std::shared_ptr<const tracking::BuildingMap> buildings_;
  std::optional<tracking::Measurement> last_measurement_;
  // What perceive() found, for decide(); sized once.
  std::vector<const AgentMessage*> heard_;  // by slot: latest_ of a heard partner, else nullptr
  tracking::Track fused_;
  bool has_estimate_ = false;
  guidance::PositionSequence target_positions_;
  double predict_us_ = 0;  // wall time of the prediction, counted as guidance time
};

}  // namespace standoff::cosim
