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
      depth_(std::max(0, options.delay_steps) + 1),
      rng_(seed),
      ring_(static_cast<size_t>(agents) * depth_,
            Sent{presized(plan_steps), 0, std::vector<char>(agents, 0)}),
      silenced_(agents, false),
      bad_(static_cast<size_t>(agents) * agents, 0),
      newest_(agents, nullptr),
      delivered_(agents, presized(plan_steps)) {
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

void Link::spill(int entry) {
  Sent& e = ring_[entry];
  for (int receiver = 0; receiver < agents_; ++receiver) {
    if (!e.pending[receiver]) continue;
    spilled_.push_back({e.message, receiver, e.arrival_step});
    e.pending[receiver] = 0;
  }
}

void Link::send(const AgentMessage& message, int step) {
  const int sender = message.sender;
  if (silenced_[sender]) return;
  const int entry = sender * depth_ + ((step % depth_) + depth_) % depth_;
  // In a team that collects every step the entry's message arrived and was taken a step ago.
  spill(entry);
  Sent& e = ring_[entry];
  e.message = message;
  e.arrival_step = step + options_.delay_steps;
  for (int receiver = 0; receiver < agents_; ++receiver) {
    if (receiver == sender || silenced_[receiver]) continue;
    e.pending[receiver] = !drawLoss(sender, receiver);
  }
}

const std::vector<const AgentMessage*>& Link::deliver(int receiver, int step) {
  // Everything that has arrived leaves the link; of each sender only the newest is handed over.
  std::fill(newest_.begin(), newest_.end(), nullptr);
  auto consider = [&](const AgentMessage& m) {
    const AgentMessage*& newest = newest_[m.sender];
    if (!newest || newest->sent_step < m.sent_step) newest = &m;
  };
  for (Sent& e : ring_) {
    if (!e.pending[receiver] || e.arrival_step > step) continue;
    e.pending[receiver] = 0;
    consider(e.message);
  }
  for (const Spilled& f : spilled_)
    if (f.receiver == receiver && f.arrival_step <= step) consider(f.message);
  delivery_.clear();
  for (int sender = 0; sender < agents_; ++sender) {
    if (!newest_[sender]) continue;
    delivered_[sender] = *newest_[sender];
    delivery_.push_back(&delivered_[sender]);
  }
  spilled_.erase(std::remove_if(spilled_.begin(), spilled_.end(),
                                [&](const Spilled& f) {
                                  return f.receiver == receiver && f.arrival_step <= step;
                                }),
                 spilled_.end());
  return delivery_;
}

void Link::silence(int agent) {
  silenced_[agent] = true;
  // What was still on its way to it is dropped (nothing collects it any more); what it sent
  // before still arrives.
  for (Sent& e : ring_) e.pending[agent] = 0;
  spilled_.erase(std::remove_if(spilled_.begin(), spilled_.end(),
                                [&](const Spilled& f) { return f.receiver == agent; }),
                 spilled_.end());
}

}  // namespace standoff::cosim
