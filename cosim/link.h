#pragma once
// The communication link between UAV agents. An agent knows of its partners only what the link
// delivered: the paper's decentralised structure made explicit, so that delay and loss can be
// simulated. The ideal link (no delay, no loss) is the paper's assumption.
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "tracking/types.h"

namespace standoff::cosim {

// What one agent tells the others each control step.
struct AgentMessage {
  int sender = -1;
  int sent_step = -1;                 // control step at which it was sent
  Eigen::Matrix<double, 5, 1> state;  // sender's UAV state (x, y, psi, v, omega)
  std::vector<Eigen::Vector2d> plan;  // sender's last optimal control sequence (u0 first)
  bool has_track = false;             // false until the sender's EKF has a track
  tracking::Track track;              // sender's local (unfused) target track
};

struct LinkOptions {
  int delay_steps = 0;            // a message sent at step k arrives at step k + delay
  double loss_probability = 0.0;  // long-run fraction of messages lost, per sender and receiver
  // 0: each message is lost independently. L >= 1: losses come in bursts of mean length L steps
  // (a two-state Gilbert-Elliott channel per sender and receiver: everything is lost in the bad
  // state, which ends with probability 1/L per step), with the same long-run loss fraction.
  double burst_length = 0.0;
};

class Link {
 public:
  Link(int agents, const LinkOptions& options, uint64_t seed);

  // Hands a message to the link at `step`.
  void send(const AgentMessage& message, int step);
  // The messages that arrive at `receiver` at `step` (at most one per sender, the newest).
  std::vector<AgentMessage> deliver(int receiver, int step);
  // Stop carrying anything to or from this agent (a lost UAV).
  void silence(int agent);

 private:
  bool drawLoss(int sender, int receiver);

  struct InFlight {
    AgentMessage message;
    int receiver;
    int arrival_step;
  };
  int agents_;
  LinkOptions options_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<InFlight> in_flight_;
  std::vector<bool> silenced_;
  std::vector<char> bad_;  // burst state of each (sender, receiver) channel
};

}  // namespace standoff::cosim
