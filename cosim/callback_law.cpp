#include "cosim/callback_law.h"

#include <stdexcept>
#include <utility>

namespace standoff::cosim {

CallbackLaw::CallbackLaw(const AgentConfig& config, Decide decide)
    : decide_(std::move(decide)), plan_(guidance::ControlSequence::Zero(2, config.nmpc.horizon)) {
  if (!decide_) throw std::invalid_argument("CallbackLaw: no decide function");
  // Before the first step: the nominal orbit the agent holds without an estimate.
  plan_.row(0).setConstant(config.limits.v0);
  plan_.row(1).setConstant(config.limits.v0 / config.nmpc.rd);
}

LawOutput CallbackLaw::decide(const LawInput& in) {
  LawOutput out;
  out.command = decide_(in);
  plan_.colwise() = out.command;
  return out;
}

}  // namespace standoff::cosim
