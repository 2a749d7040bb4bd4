#pragma once
// Lyapunov vector field guidance (the paper's baseline) as a guidance law: phase kept against
// the counter-clockwise neighbour's position, predicted to now from its last message.
#include "cosim/agent_config.h"
#include "cosim/guidance_law.h"
#include "guidance/prediction_model.h"

namespace standoff::cosim {

class LvfgLaw : public GuidanceLaw {
 public:
  explicit LvfgLaw(const AgentConfig& config);

  LawOutput decide(const LawInput& in) override;
  // LVFG has no plan: it sends its current command held over the horizon.
  const guidance::ControlSequence& plan() const override { return plan_; }

 private:
  guidance::LvfgOptions options_;
  guidance::AircraftLimits limits_;
  int horizon_;
  double nominal_speed_;
  // The neighbour is predicted with the NMPC's model, as an NMPC agent would predict it.
  guidance::PredictionModel model_;
  guidance::ControlSequence plan_;
  guidance::PositionSequence neighbour_;  // workspace: the neighbour's predicted positions
};

}  // namespace standoff::cosim
