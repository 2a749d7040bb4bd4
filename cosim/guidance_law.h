#pragma once
// The seam between a UAV agent and its guidance law. The agent owns sensing, fusion, prediction
// and the link; a law only turns what the agent knows this step into a command and the plan it
// tells its partners. Each law owns a workspace sized once, at construction, for the team and the
// horizon, so that decide() does not touch the heap.
#include <optional>
#include <vector>

#include "cosim/link.h"
#include "cosim/team_view.h"
#include "guidance/nmpc_controller.h"
#include "guidance/prediction_model.h"
#include "guidance/wind_estimator.h"
#include "tracking/types.h"

namespace standoff::cosim {

// What the agent knows at one control step, as the law sees it.
struct LawInput {
  int step;
  const guidance::UavState& own;  // the agent's own state now
  const tracking::Track& fused;   // the fused target track
  // The fused track predicted with the target model, k = 0..N (N = nmpc.horizon).
  const guidance::PositionSequence& target_positions;
  const TeamView& view;  // who the agent believes alive, and the spacing it wants
  // By slot: the newest message of each partner the agent still takes as alive; nullptr for
  // itself, for a partner never heard and for one taken as lost.
  const std::vector<const AgentMessage*>& partners;
  // The agent's own radar return of this step; empty when the car was not detected.
  const std::optional<tracking::Measurement>& measurement;
  // The wind the law predicts and compensates with, m/s: the aircraft's own estimate (the mean of
  // its ground minus air velocity, and the gust of now with its decay), or zero with
  // wind.compensation off. Never the true wind.
  const guidance::WindKnowledge& wind;
};

struct LawOutput {
  guidance::Control command{0, 0};  // the law's own command, before the aircraft saturates it
  int iterations = 0;
  // The solver's verdict. A law without an iterative solver (LVFG) always converges.
  guidance::SolveStatus status = guidance::SolveStatus::Converged;
};

class GuidanceLaw {
 public:
  virtual ~GuidanceLaw() = default;
  // One control step. Must not allocate.
  virtual LawOutput decide(const LawInput& in) = 0;
  // The plan this agent sends its partners (2 x N controls, u0 first), as of the last decide();
  // before the first one, the law's initial guess.
  virtual const guidance::ControlSequence& plan() const = 0;
};

}  // namespace standoff::cosim
