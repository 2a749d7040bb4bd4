#pragma once
// A guidance law whose command comes from outside the registry, one call per control step: the
// Python API's laws and its step-by-step environment (python/). It flies under the same hard
// limits as every law (the agent saturates what it returns). It has no plan of its own: what it
// tells its partners is its last command held over the horizon, as LVFG does.
#include <functional>

#include "cosim/agent_config.h"
#include "cosim/guidance_law.h"

namespace standoff::cosim {

class CallbackLaw : public GuidanceLaw {
 public:
  // Returns the command (u_v, u_omega) for what the agent knows; may throw to end the run.
  using Decide = std::function<guidance::Control(const LawInput&)>;

  CallbackLaw(const AgentConfig& config, Decide decide);

  LawOutput decide(const LawInput& in) override;
  const guidance::ControlSequence& plan() const override { return plan_; }

 private:
  Decide decide_;
  guidance::ControlSequence plan_;
};

}  // namespace standoff::cosim
