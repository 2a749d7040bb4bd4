#pragma once
// The scenario's link section: the channel between the agents (cosim/link.h) and how long an
// agent waits before taking a silent partner as lost, with its keys declared once
// (options/option_keys.h). The paper's assumption is the ideal link: no delay, no loss.
#include <string>
#include <vector>

#include "options/option_keys.h"

namespace standoff::cosim {

struct LinkOptions {
  static constexpr const char* kSection = "link";
  int delay_steps = 0;            // a message sent at step k arrives at step k + delay
  double loss_probability = 0.0;  // long-run fraction of messages lost, per sender and receiver
  // 0: each message is lost independently. L >= 1: losses come in bursts of mean length L steps
  // (a two-state Gilbert-Elliott channel per sender and receiver: everything is lost in the bad
  // state, which ends with probability 1/L per step), with the same long-run loss fraction.
  double burst_length = 0.0;
  // A partner silent for more control steps is taken as lost. Read by the agents (their team
  // view), not by the Link, which carries what it is given.
  int timeout_steps = 6;

  static const std::vector<options::Key<LinkOptions>>& keys() {
    using S = LinkOptions;
    using options::closed;
    static const std::vector<options::Key<S>> k = {
        {"delay_steps", &S::delay_steps, closed(0, 1000), "control steps a message takes"},
        {"loss_probability", &S::loss_probability, closed(0, 1),
         "long-run fraction of messages lost"},
        {"burst_length", &S::burst_length, closed(0, 1e4), "mean steps; 0 = off"},
        {"timeout_steps", &S::timeout_steps, closed(1, 1e6), "> delay_steps"},
    };
    return k;
  }
  void validate() const {
    options::checkRanges(*this);
    if (timeout_steps <= delay_steps)
      throw options::OptionError(
          "'link.timeout_steps' must exceed link.delay_steps (else every partner would always "
          "look lost)");
    // Gilbert-Elliott: a burst ends with probability 1/L per step, so it lasts at least one step,
    // and the loss fraction p needs P(good -> bad) = p / ((1 - p) L) <= 1.
    const double L = burst_length;
    if (L > 0 && L < 1)
      throw options::OptionError("'link.burst_length' must be 0 or at least 1 step");
    if (L > 0 && loss_probability > L / (L + 1))
      throw options::OptionError(
          "'link.burst_length' is too short for link.loss_probability (needs loss_probability <= "
          "L / (L + 1))");
  }
};

}  // namespace standoff::cosim
