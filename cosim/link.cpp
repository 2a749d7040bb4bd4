#include "cosim/link.h"

#include <algorithm>

namespace standoff::cosim {

Link::Link(int agents, const LinkOptions& options, uint64_t seed)
    : agents_(agents),
      options_(options),
      rng_(seed),
      silenced_(agents, false),
      bad_(static_cast<size_t>(agents) * agents, 0) {}

bool Link::drawLoss(int sender, int receiver) {
  // One draw per message and receiver whatever the options, so that one seed gives the same
  // draws whether or not losses are switched on elsewhere in the run.
  const double u = uniform_(rng_);
  const double p = options_.loss_probability;
  if (options_.burst_length <= 0) return u < p;
  // Gilbert-Elliott: leave the bad state with r = 1/L, enter it with q = p r / (1 - p), so the
  // stationary loss fraction q / (q + r) is p.
  const double r = 1.0 / options_.burst_length;
  const double q = p >= 1 ? 1.0 : std::min(1.0, p * r / (1 - p));
  char& bad = bad_[static_cast<size_t>(sender) * agents_ + receiver];
  bad = bad ? u >= r : u < q;
  return bad != 0;
}

void Link::send(const AgentMessage& message, int step) {
  if (silenced_[message.sender]) return;
  for (int receiver = 0; receiver < agents_; ++receiver) {
    if (receiver == message.sender || silenced_[receiver]) continue;
    if (!drawLoss(message.sender, receiver))
      in_flight_.push_back({message, receiver, step + options_.delay_steps});
  }
}

std::vector<AgentMessage> Link::deliver(int receiver, int step) {
  std::vector<AgentMessage> out;
  auto arrived = [&](const InFlight& f) {
    return f.receiver == receiver && f.arrival_step <= step;
  };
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
