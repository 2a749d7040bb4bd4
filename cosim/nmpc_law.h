#pragma once
// The decentralised NMPC as a guidance law: builds the problem from the agent's knowledge in a
// workspace sized for the team and horizon, warm-starts from its last plan (eq. 58) and solves.
#include <vector>

#include "cosim/agent_config.h"
#include "cosim/guidance_law.h"
#include "guidance/nmpc_controller.h"

namespace standoff::cosim {

class NmpcLaw : public GuidanceLaw {
 public:
  explicit NmpcLaw(const AgentConfig& config);

  LawOutput decide(const LawInput& in) override;
  const guidance::ControlSequence& plan() const override { return plan_; }

 private:
  // Makes problem_.partners hold `count` entries, moving pre-sized ones between it and spare_
  // so that neither their trajectories nor the vectors are ever reallocated.
  void usePartners(int count);

  guidance::NmpcController controller_;
  guidance::ControlSequence plan_;
  guidance::NmpcProblem problem_;
  double speed_margin_mps_;  // the aircraft's vmax: how far the airspeed may leave v0
  bool phase_relief_;
  std::vector<guidance::PartnerPrediction> spare_;
};

}  // namespace standoff::cosim
