#include "cosim/uav_agent.h"

#include <chrono>
#include <cmath>

#include "cosim/law_registry.h"
#include "cosim/tracker_registry.h"

namespace standoff::cosim {
namespace {

using guidance::Control;

double microsecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

// An empty message whose plan already has the horizon's size, so that copying a partner's
// message into it never reallocates.
AgentMessage presizedMessage(int horizon) {
  AgentMessage m;
  m.plan.setZero(2, horizon);
  return m;
}

}  // namespace

UavAgent::UavAgent(const AgentConfig& config, const guidance::UavState& initial,
                   uint64_t radar_seed)
    : config_(config),
      state_(initial),
      wind_estimator_(config.Ts(), config.wind_estimate_tau_s),
      radar_(config.radar, radar_seed),
      tracker_(makeTargetTracker(config)),
      law_(makeGuidanceLaw(config)),
      latest_(config.team_size, presizedMessage(config.nmpc.horizon)),
      has_latest_(config.team_size, 0),
      view_(config.id, config.team_size, config.timeout_steps),
      heard_(config.team_size, nullptr),
      target_positions_(2, config.nmpc.horizon + 1) {}

void UavAgent::sense(const Eigen::Vector2d& target_true, const Eigen::Vector2d& wind) {
  wind_ = wind;
  wind_estimator_.update(groundVelocity(), guidance::airVelocity(state_));
  if (config_.wind_compensation) law_wind_ = wind_estimator_.knowledge(config_.gust_decay);
  const Eigen::Vector2d own(state_(guidance::kX), state_(guidance::kY));
  std::optional<tracking::Measurement> z = radar_.sample(target_true, own);
  // The radar draws its noise whatever the buildings do, so that the noise stream of a run with
  // occlusion is that of the same run without it.
  blocked_ = buildings_ && buildings_->blocks(own, config_.altitude_m, target_true, kCarHeightM);
  if (blocked_) z.reset();
  measured_ = tracker_->step(z, own, radar_.noiseCovariance());
  last_measurement_ = z;
}

void UavAgent::writeMessage(int step, AgentMessage& out) const {
  out.sender = config_.id;
  out.sent_step = step;
  out.state = state_;
  out.plan = law_->plan();
  out.has_track = tracker_->hasTrack();
  if (out.has_track) out.track = tracker_->localTrack();
}

void UavAgent::receive(const std::vector<const AgentMessage*>& messages) {
  for (const AgentMessage* m : messages) {
    const int from = m->sender;
    if (!has_latest_[from] || latest_[from].sent_step < m->sent_step) {
      latest_[from] = *m;
      has_latest_[from] = 1;
    }
    view_.heard(from, m->sent_step);
  }
}

bool UavAgent::heard(int slot) const {
  return slot != config_.id && has_latest_[slot] && view_.alive(slot);
}

void UavAgent::perceive(int step) {
  view_.update(step);
  for (int j = 0; j < config_.team_size; ++j) heard_[j] = heard(j) ? &latest_[j] : nullptr;
  // Fusion: own track with what the partners still heard last said about theirs.
  tracker_->clearPartners();
  if (config_.fusion)
    for (const AgentMessage* m : heard_)
      if (m && m->has_track) tracker_->addPartner(m->track, step - m->sent_step);
  has_estimate_ = tracker_->fuse(fused_);
  predict_us_ = 0;
  if (!has_estimate_) return;
  const auto start = std::chrono::steady_clock::now();
  tracker_->predictPositions(fused_.x, target_positions_);
  predict_us_ = microsecondsSince(start);
}

LawInput UavAgent::lawInput(int step) const {
  return {step, state_, fused_, target_positions_, view_, heard_, last_measurement_, law_wind_};
}

AgentDecision UavAgent::decide(int step) {
  AgentDecision d;
  d.has_estimate = has_estimate_;
  d.fused = fused_;
  if (!d.has_estimate) {
    // Nothing known of the target yet: hold a nominal orbit until a detection arrives.
    d.command = Control(config_.limits.v0, config_.limits.v0 / config_.nmpc.rd);
  } else {
    const auto start = std::chrono::steady_clock::now();
    const LawOutput out = law_->decide(lawInput(step));
    d.command = out.command;
    d.iterations = out.iterations;
    d.status = out.status;
    d.solve_us = predict_us_ + microsecondsSince(start);
  }
  d.flown = config_.limits.applied(d.command);
  return d;
}

void UavAgent::fly(const Control& flown) {
  state_ = guidance::integrateTruth(state_, flown, config_.Ts(), config_.truth_substeps,
                                    config_.dynamics, wind_);
}

}  // namespace standoff::cosim
