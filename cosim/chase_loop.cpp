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
        (uav >= 0 ? " of " + std::string(lawName(team.law())) + " UAV " + std::to_string(uav)
                  : std::string()) +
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
    u.team_size = u.lost ? 0 : a.teamView().size();
    if (!u.lost) guidance_s += d.solve_us * 1e-6;
  }
}

}  // namespace

ChaseLoopResult runChaseLoop(TrafficSource& source, std::vector<Team>& teams,
                             const ChaseLoopOptions& options,
                             const std::vector<ChaseObserver*>& observers) {
  ChaseLoopResult result;
  // Sized once: the loop itself allocates nothing per step.
  std::vector<std::vector<UavSample>> samples;
  for (const Team& team : teams) samples.emplace_back(team.size());
  std::vector<const std::vector<AgentDecision>*> decisions(teams.size(), nullptr);
  std::vector<LawStep> laws;
  laws.reserve(teams.size());
  TargetTruth truth = source.current();
  for (int step = 0;; ++step) {
    if (options.interrupted && options.interrupted()) throw Interrupted("interrupted");
    for (size_t l = 0; l < teams.size(); ++l) {
      decisions[l] = &teams[l].decide(step, truth.position);
      if (!laws.empty() && &laws[l].decisions != decisions[l])
        throw std::logic_error("Team::decide must return its own, stable decisions");
      checkFinite(teams[l], truth);
      fillSamples(teams[l], *decisions[l], samples[l], result.guidance_s);
    }
    // A team's decisions live in the team, so the views made at the first step stay valid.
    if (laws.empty())
      for (size_t l = 0; l < teams.size(); ++l)
        laws.push_back({teams[l], *decisions[l], samples[l]});
    const ChaseStep view{step, truth, laws, source.nearbyVehicles(), source.nearbySignals()};
    for (ChaseObserver* o : observers) o->onStep(view);
    result.last = truth;
    if (truth.t + options.Ts > options.duration_s + 1e-9) break;
    for (Team& team : teams) team.fly();
    const auto t0 = Clock::now();
    truth = source.advance(options.Ts);
    result.traffic_s += secondsSince(t0);
    if (source.driveEnd() != DriveEnd::Running) {
      result.end_reason = source.driveEnd() == DriveEnd::Arrived ? "arrived" : "teleported";
      break;
    }
  }
  return result;
}

}  // namespace standoff::cosim
