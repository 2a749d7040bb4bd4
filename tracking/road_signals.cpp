#include "tracking/road_signals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tracking/turn_prior.h"

namespace standoff::tracking {
namespace {

SignalAspect aspectOf(char c) {
  switch (c) {
    case 'G':
    case 'g':
    case 'o':
    case 'O':
    case 's':
      return SignalAspect::Go;
    case 'y':
    case 'Y':
      return SignalAspect::Yellow;
    case 'r':
    case 'u':
      return SignalAspect::Stop;
    default:
      return SignalAspect::Unknown;
  }
}

}  // namespace

int RoadSignals::addProgram(SignalProgram program) {
  const std::string name = "traffic light '" + program.id + "'";
  if (program.phases.empty()) throw std::invalid_argument(name + ": no phase");
  double cycle = 0;
  for (const SignalPhase& phase : program.phases) {
    if (!(std::isfinite(phase.duration_s) && phase.duration_s > 0))
      throw std::invalid_argument(name + ": a phase's duration is not positive");
    cycle += phase.duration_s;
  }
  const int n = static_cast<int>(program.phases.size());
  if (program.phase_at_start < 0 || program.phase_at_start >= n)
    throw std::invalid_argument(name + ": start phase out of range");
  const double duration = program.phases[program.phase_at_start].duration_s;
  // SUMO reports the switch time in whole milliseconds; allow that much past the duration.
  if (!(program.remaining_at_start_s > 0 && program.remaining_at_start_s <= duration + 1e-3))
    throw std::invalid_argument(name + ": remaining time of the start phase out of range");
  program.remaining_at_start_s = std::min(program.remaining_at_start_s, duration);
  programs_.push_back(std::move(program));
  cycle_s_.push_back(cycle);
  return static_cast<int>(programs_.size()) - 1;
}

void RoadSignals::control(const RoadMap& map, int from, int next, int program, int link_index) {
  if (from < 0 || from >= map.laneCount() || from >= static_cast<int>(links_.size()))
    throw std::invalid_argument("signal link: lane index out of range");
  const std::vector<int>& successors = map.lane(from).successors;
  if (std::find(successors.begin(), successors.end(), next) == successors.end())
    throw std::invalid_argument("signal link: lane '" + map.lane(next).id +
                                "' does not follow lane '" + map.lane(from).id + "'");
  if (program < 0 || program >= programCount() || link_index < 0)
    throw std::invalid_argument("signal link: program or link index out of range");
  for (Link& link : links_[from])
    if (link.next == next) {
      link = {next, program, link_index};
      return;
    }
  links_[from].push_back({next, program, link_index});
}

const RoadSignals::Link* RoadSignals::find(int from, int next) const {
  if (from < 0 || from >= static_cast<int>(links_.size())) return nullptr;
  for (const Link& link : links_[from])
    if (link.next == next) return &link;
  return nullptr;
}

RoadSignals::PhaseAt RoadSignals::phaseAt(int program_index, double t) const {
  const SignalProgram& program = programs_[program_index];
  const int n = static_cast<int>(program.phases.size());
  const int first = program.phase_at_start;
  if (t < program.remaining_at_start_s)
    return {first, program.phases[first].duration_s - program.remaining_at_start_s + t};
  double into = std::fmod(t - program.remaining_at_start_s, cycle_s_[program_index]);
  int phase = first;
  for (int i = 1; i <= n; ++i) {
    phase = (first + i) % n;
    // i == n: rounding left `into` a hair past the cycle; it is the start phase's end.
    if (into < program.phases[phase].duration_s || i == n) break;
    into -= program.phases[phase].duration_s;
  }
  return {phase, std::min(into, program.phases[phase].duration_s)};
}

SignalAspect RoadSignals::aspectIn(const Link& link, int phase) const {
  const std::string& state = programs_[link.program].phases[phase].state;
  if (link.index >= static_cast<int>(state.size())) return SignalAspect::Unknown;
  return aspectOf(state[link.index]);
}

SignalState RoadSignals::state(int from, int next, double t) const {
  const Link* link = find(from, next);
  if (!link) return {};
  const PhaseAt at = phaseAt(link->program, std::max(0.0, t));
  return {aspectIn(*link, at.phase), at.since_s};
}

double RoadSignals::nextGo(int from, int next, double t) const {
  const Link* link = find(from, next);
  t = std::max(0.0, t);
  if (!link) return t;
  const SignalProgram& program = programs_[link->program];
  const int n = static_cast<int>(program.phases.size());
  PhaseAt at = phaseAt(link->program, t);
  SignalAspect aspect = aspectIn(*link, at.phase);
  if (aspect == SignalAspect::Go || aspect == SignalAspect::Unknown) return t;
  // From the end of the phase shown now, phase by phase, for one cycle.
  double start = t + program.phases[at.phase].duration_s - at.since_s;
  for (int i = 1; i <= n; ++i) {
    const int phase = (at.phase + i) % n;
    aspect = aspectIn(*link, phase);
    if (aspect == SignalAspect::Go || aspect == SignalAspect::Unknown) return start;
    start += program.phases[phase].duration_s;
  }
  return std::numeric_limits<double>::infinity();  // the link never opens
}

LightAhead lightAhead(const RoadMap& map, const RoadSignals& signals, int lane, double s,
                      double near_line_m) {
  LightAhead ahead;
  const RoadLane& on = map.lane(lane);
  if (on.internal) {
    if (s >= near_line_m || on.predecessors.size() != 1) return ahead;
    const int from = on.predecessors[0];
    if (signals.state(from, lane, 0).aspect == SignalAspect::Unknown) return ahead;
    return {from, lane, std::max(0.0, -s)};
  }
  if (!signals.controlsLaneEnd(lane)) return ahead;
  const int toward = straightestSuccessor(map, lane, kMaxTurnSuccessors);
  if (toward < 0) return ahead;
  return {lane, toward, std::max(0.0, on.length_m - s)};
}

}  // namespace standoff::tracking
