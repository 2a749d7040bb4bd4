#include "cosim/link.h"

#include <algorithm>

namespace standoff::cosim {
namespace {

AgentMessage presized(int plan_steps) {
  AgentMessage m;
  m.plan.setZero(2, plan_steps);
  return m;
}

}  // namespace

Link::Link(int agents, const LinkOptions& options, uint64_t seed, int plan_steps)
    : agents_(agents),
      options_(options),
      plan_steps_(plan_steps),
      rng_(seed),
      silenced_(agents, false),
      bad_(static_cast<size_t>(agents) * agents, 0),
      newest_(agents, -1),
      delivered_(agents, presized(plan_steps)) {
  // A message is in flight delay_steps + 1 steps at most when every receiver collects its
  // messages each step (as the team does), so this many slots hold a whole team's traffic.
  const size_t bound =
      static_cast<size_t>(std::max(0, options.delay_steps) + 1) * agents * std::max(0, agents - 1);
  slots_.assign(bound, InFlight{presized(plan_steps), -1, 0, false});
  delivery_.reserve(agents);
}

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

AgentMessage& Link::freeSlot(int receiver, int arrival_step) {
  auto slot = std::find_if(slots_.begin(), slots_.end(), [](const InFlight& f) { return !f.busy; });
  if (slot == slots_.end()) {
    // A receiver that does not collect every step (a test, a lost UAV's inbox): grow.
    slots_.push_back({presized(plan_steps_), -1, 0, false});
    slot = slots_.end() - 1;
  }
  slot->receiver = receiver;
  slot->arrival_step = arrival_step;
  slot->busy = true;
  return slot->message;
}

void Link::send(const AgentMessage& message, int step) {
  if (silenced_[message.sender]) return;
  for (int receiver = 0; receiver < agents_; ++receiver) {
    if (receiver == message.sender || silenced_[receiver]) continue;
    if (!drawLoss(message.sender, receiver))
      freeSlot(receiver, step + options_.delay_steps) = message;
  }
}

const std::vector<const AgentMessage*>& Link::deliver(int receiver, int step) {
  // Everything that has arrived leaves the link; of each sender only the newest is handed over.
  std::fill(newest_.begin(), newest_.end(), -1);
  for (int i = 0; i < static_cast<int>(slots_.size()); ++i) {
    InFlight& f = slots_[i];
    if (!f.busy || f.receiver != receiver || f.arrival_step > step) continue;
    f.busy = false;
    int& newest = newest_[f.message.sender];
    if (newest < 0 || slots_[newest].message.sent_step < f.message.sent_step) newest = i;
  }
  delivery_.clear();
  for (int sender = 0; sender < agents_; ++sender) {
    if (newest_[sender] < 0) continue;
    delivered_[sender] = slots_[newest_[sender]].message;
    delivery_.push_back(&delivered_[sender]);
  }
  return delivery_;
}

void Link::silence(int agent) { silenced_[agent] = true; }

}  // namespace standoff::cosim
