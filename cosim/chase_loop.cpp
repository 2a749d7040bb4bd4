#include "cosim/chase_loop.h"

#include <stdexcept>

#include "common/stopwatch.h"
#include "cosim/errors.h"

namespace standoff::cosim {
namespace {

using Clock = common::SteadyClock;
using common::secondsSince;

// A diverged integration or estimate must fail the run, not be averaged into its metrics.
void checkFinite(const Team& team, const TargetTruth& truth) {
  const char* what = nullptr;
  int uav = -1;
  if (!truth.position.allFinite() || !truth.velocity.allFinite()) what = "the target's truth";
  for (int i = 0; i < team.size() && !what; ++i) {
    if (team.lost(i)) continue;
    const UavAgent& a = team.agent(i);
    if (!a.state().allFinite()) what = "the aircraft state";
    const tracking::TargetTracker& tracker = a.tracker();
    if (tracker.hasTrack() && !tracker.localTrack().x.allFinite()) what = "the target estimate";
    uav = i;
  }
  if (what)
    throw SimulationError(
        std::string(what) +
        (uav >= 0 ? " of " + team.name() + " UAV " + std::to_string(uav) : std::string()) +
        " became NaN or infinite at t = " + std::to_string(truth.t) +
        " s (the integration diverged: check uav.tau_v, uav.tau_w, "
        "uav.truth_substeps and the coordinates)");
}

// The UAVs of one team as the metrics see them at this step.
void fillSamples(const Team& team, const std::vector<AgentDecision>& decisions,
                 std::vector<UavSample>& samples, double& guidance_s) {
  for (int i = 0; i < team.size(); ++i) {
    const UavAgent& a = team.agent(i);
    const AgentDecision& d = decisions[i];
    UavSample& u = samples[i];
    u = UavSample{};
    u.position = a.state().head<2>();
    u.command = d.command;
    u.flown = d.flown;
    u.fused_estimate = tracking::positionOf(d.fused.x);
    const tracking::TargetTracker& tracker = a.tracker();
    u.own_estimate = tracking::positionOf(tracker.localTrack().x);
    u.has_estimate = d.has_estimate && tracker.hasTrack();
    u.solve_us = d.solve_us;
    u.converged = d.converged();
    u.lost = team.lost(i);
    u.measured = !u.lost && a.measuredThisStep();
    u.blocked = !u.lost && a.blockedThisStep();
    u.team_size = u.lost ? 0 : a.teamView().size();
    if (!u.lost) guidance_s += d.solve_us * 1e-6;
  }
}

}  // namespace

ChaseLoop::ChaseLoop(TrafficSource& source, std::vector<Team>& teams,
                     const ChaseLoopOptions& options, const std::vector<ChaseObserver*>& observers)
    : source_(source),
      teams_(teams),
      options_(options),
      observers_(observers),
      truth_(source.current()) {
  for (const Team& team : teams_) samples_.emplace_back(team.size());
  laws_.reserve(teams_.size());
}

void ChaseLoop::perceive() {
  if (options_.interrupted && options_.interrupted()) throw Interrupted("interrupted");
  for (Team& team : teams_) team.perceive(step_, truth_.position);
}

bool ChaseLoop::finishStep() {
  for (size_t l = 0; l < teams_.size(); ++l) {
    const std::vector<AgentDecision>& decisions = teams_[l].decide(step_);
    if (l < laws_.size() && &laws_[l].decisions != &decisions)
      throw std::logic_error("Team::decide must return its own, stable decisions");
    checkFinite(teams_[l], truth_);
    fillSamples(teams_[l], decisions, samples_[l], result_.guidance_s);
    // A team's decisions live in the team, so the views made at the first step stay valid.
    if (laws_.size() == l) laws_.push_back({teams_[l], decisions, samples_[l]});
  }
  const ChaseStep view{step_, truth_, laws_, source_.nearbyVehicles(), source_.nearbySignals()};
  for (ChaseObserver* o : observers_) o->onStep(view);
  result_.last = truth_;
  if (finalStep()) return false;
  for (Team& team : teams_) team.fly();
  const auto t0 = Clock::now();
  truth_ = source_.advance(options_.Ts);
  result_.traffic_s += secondsSince(t0);
  ++step_;
  if (source_.driveEnd() != DriveEnd::Running) {
    result_.end_reason = source_.driveEnd() == DriveEnd::Arrived ? "arrived" : "teleported";
    return false;
  }
  return true;
}

bool ChaseLoop::finalStep() const { return truth_.t + options_.Ts > options_.duration_s + 1e-9; }

ChaseLoopResult runChaseLoop(TrafficSource& source, std::vector<Team>& teams,
                             const ChaseLoopOptions& options,
                             const std::vector<ChaseObserver*>& observers) {
  ChaseLoop loop(source, teams, options, observers);
  do loop.perceive();
  while (loop.finishStep());
  return loop.result();
}

}  // namespace standoff::cosim
