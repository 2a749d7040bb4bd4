#pragma once
// The communication link between UAV agents. An agent knows of its partners only what the link
// delivered: the paper's decentralised structure made explicit, so that delay and loss can be
// simulated. The ideal link (no delay, no loss) is the paper's assumption.
//
// A message is stored once per sender, in a ring of delay_steps + 1 entries, with one flag per
// receiver (not lost, not yet delivered); a delivery is copied into buffers sized for the team.
// For a team whose agents collect their messages every step that holds everything in flight, so
// send() and deliver() do not touch the heap. (A receiver that does not collect keeps its
// messages all the same: an entry still pending when its ring slot is reused spills to a list.)
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "cosim/link_options.h"
#include "guidance/prediction_model.h"
#include "tracking/types.h"

namespace standoff::cosim {

// What one agent tells the others each control step.
struct AgentMessage {
  int sender = -1;
  int sent_step = -1;                 // control step at which it was sent
  Eigen::Matrix<double, 5, 1> state;  // sender's UAV state (x, y, psi, v, omega)
  guidance::ControlSequence plan;     // sender's last optimal control sequence (column 0 = u0)
  bool has_track = false;             // false until the sender's EKF has a track
  tracking::Track track;              // sender's local (unfused) target track
};

class Link {
 public:
  // plan_steps: the length of the plans the messages carry (the horizon), so that the link's
  // buffers are sized for them up front.
  Link(int agents, const LinkOptions& options, uint64_t seed, int plan_steps = 0);

  // Hands a message to the link at `step`.
  void send(const AgentMessage& message, int step);
  // The messages that arrive at `receiver` at `step`: at most one per sender, the newest, in
  // sender order. The pointers stay valid until the next deliver().
  const std::vector<const AgentMessage*>& deliver(int receiver, int step);
  // Stop carrying anything to or from this agent (a lost UAV): it sends nothing more, and what
  // was on its way to it is dropped; what it sent before still arrives.
  void silence(int agent);

 private:
  bool drawLoss(int sender, int receiver);
  // Moves what `entry` still holds for its receivers to the spill list.
  void spill(int entry);

  struct Sent {
    AgentMessage message;
    int arrival_step = 0;
    std::vector<char> pending;  // by receiver: to be delivered (not lost, not yet collected)
  };
  struct Spilled {
    AgentMessage message;
    int receiver;
    int arrival_step;
  };
  int agents_;
  LinkOptions options_;
  int depth_;  // ring entries per sender: delay_steps + 1
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<Sent> ring_;  // sender-major: entry sender * depth_ + step mod depth_
  std::vector<Spilled> spilled_;
  std::vector<bool> silenced_;
  std::vector<char> bad_;  // burst state of each (sender, receiver) channel
  // deliver()'s buffers: the newest arrived message of each sender, its copy, and the answer.
  std::vector<const AgentMessage*> newest_;
  std::vector<AgentMessage> delivered_;
  std::vector<const AgentMessage*> delivery_;
};

}  // namespace standoff::cosim
