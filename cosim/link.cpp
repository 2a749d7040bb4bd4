#include "cosim/link.h"

#include <algorithm>

namespace standoff::cosim {

Link::Link(int agents, const LinkOptions& options, uint64_t seed)
    : agents_(agents), options_(options), rng_(seed), silenced_(agents, false) {}

void Link::send(const AgentMessage& message, int step) {
  if (silenced_[message.sender]) return;
  for (int receiver = 0; receiver < agents_; ++receiver) {
    if (receiver == message.sender || silenced_[receiver]) continue;
    // Draw for every receiver whatever the probability, so that one seed gives the same losses
    // whether or not the loss probability is zero elsewhere in the run.
    const bool lost = uniform_(rng_) < options_.loss_probability;
    if (!lost) in_flight_.push_back({message, receiver, step + options_.delay_steps});
  }
}

std::vector<AgentMessage> Link::deliver(int receiver, int step) {
  std::vector<AgentMessage> out;
  auto arrived = [&](const InFlight& f) { return f.receiver == receiver && f.arrival_step <= step; };
  for (const InFlight& f : in_flight_) {
    if (!arrived(f)) continue;
    auto same = std::find_if(out.begin(), out.end(),
                             [&](const AgentMessage& m) { return m.sender == f.message.sender; });
    if (same == out.end())
      out.push_back(f.message);
    else if (same->sent_step < f.message.sent_step)
      *same = f.message;
  }
  in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(), arrived), in_flight_.end());
  std::sort(out.begin(), out.end(),
            [](const AgentMessage& a, const AgentMessage& b) { return a.sender < b.sender; });
  return out;
}

void Link::silence(int agent) { silenced_[agent] = true; }

}  // namespace standoff::cosim
