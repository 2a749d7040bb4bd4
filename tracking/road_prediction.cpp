#include "tracking/road_prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tracking/turn_prior.h"

namespace standoff::tracking {

int likelySuccessor(const RoadMap& map, const RoadHypotheses& hypotheses, int lane) {
  const RoadLane& from = map.lane(lane);
  if (from.successors.empty()) return -1;
  int best = -1;
  double best_weight = 0;
  for (int next : from.successors) {
    double w = 0;
    for (int i = 0; i < hypotheses.size(); ++i)
      if (hypotheses[i].lane == next) w += hypotheses[i].weight;
    if (w > best_weight) best = next, best_weight = w;
  }
  if (best >= 0) return best;
  // No hypothesis past the split yet: the prior's heaviest.
  int next[kMaxTurnSuccessors];
  double weight[kMaxTurnSuccessors];
  const int n = turnPrior(map, lane, kDefaultTurnSigmaRad, kMaxTurnSuccessors, next, weight);
  for (int i = 0; i < n; ++i)
    if (i == 0 || weight[i] > best_weight) best = next[i], best_weight = weight[i];
  return best;
}

int successorWeights(const RoadMap& map, const RoadHypotheses& hypotheses, int lane,
                     double turn_sigma_rad, int max, int* next, double* weight, int from_road) {
  const RoadLane& from = map.lane(lane);
  const int n = std::min<int>(max, static_cast<int>(from.successors.size()));
  double evidence = 0;
  for (int i = 0; i < n; ++i) {
    next[i] = from.successors[i];
    weight[i] = 0;
    for (int h = 0; h < hypotheses.size(); ++h)
      if (hypotheses[h].lane == next[i]) weight[i] += hypotheses[h].weight;
    evidence += weight[i];
  }
  // No hypothesis past the split yet: the turn prior.
  if (!(evidence > 0)) return turnPrior(map, lane, turn_sigma_rad, max, next, weight, from_road);
  double total = 0;
  for (int i = 0; i < n; ++i) total += weight[i];
  for (int i = 0; i < n; ++i) weight[i] = total > 0 ? weight[i] / total : 1.0 / n;
  return n;
}

namespace {

constexpr int kMaxBranches = 32;
constexpr double kNever = std::numeric_limits<double>::infinity();

struct Branch {
  int lane;
  double s, v, a, weight;
  int from_road = -1;  // RoadHypothesis::from_road
  // Waiting (at a line, or stopped in a queue) until chase time go_at_s; then, when
  // hold_next >= 0, the car enters that successor from the line. Not waiting: go_at_s = -inf.
  double go_at_s = -kNever;
  int hold_next = -1;
  bool launching = false;  // pulling away: constant acceleration up to the car's own limit
  // The probability that the car drives freely, and its speed factor (RoadPredictionStart):
  // the car's, carried into every branch it splits into.
  double free_flow = 0;
  double speed_factor = 1;
  // The successor the branch takes at its lane's end, once chosen (-1: not yet); whether it
  // has reached the point its braking for that link aimed at, and whether it braked for a link
  // (then it speeds up again as a pulling-away car does, up to its limit beyond the junction).
  int next = -1;
  bool approach_done = false;
  bool slowed = false;
};

// Where (before the line) and how fast at most a car arrives for the link from its lane into
// `next` (RoadPredictionOptions::junction_approach).
struct LinkTarget {
  double before_line_m = 0;
  double speed_mps = 0;
  // The link, not the next lane's limit, asks for the speed: from the target point the car
  // speeds up again (it sees the way is clear, or has stopped at the sign).
  bool link_bound = false;
};

LinkTarget linkTarget(const RoadMap& map, const RoadPredictionOptions& options, const Branch& br) {
  const RoadLane& lane = map.lane(br.lane);
  const double next_limit = br.speed_factor * map.lane(br.next).speed_limit_mps;
  const auto slot = std::find(lane.successors.begin(), lane.successors.end(), br.next);
  switch (slot != lane.successors.end()
              ? linkPriority(lane, static_cast<int>(slot - lane.successors.begin()))
              : LinkPriority::Major) {
    case LinkPriority::Minor: {
      // The speed it can stop from within the visibility distance (SUMO's vehicles approach a
      // minor link so: MSVehicle::planMoveInternal's "couldBrakeForMinor").
      const double stop_from =
          std::sqrt(2.0 * options.approach_decel_mps2 * options.foe_visibility_m);
      return {options.foe_visibility_m, std::min(stop_from, next_limit), stop_from < next_limit};
    }
    case LinkPriority::Stop:
      return {0.0, 0.0, true};
    case LinkPriority::Major:
      break;
  }
  return {0.0, next_limit, false};
}

// The distance before its lane's end at which a branch chooses its way out: where braking for
// a stop beyond the visibility distance would begin (no link asks for more), one period ahead.
double commitDistance(const RoadPredictionOptions& options, const Branch& br) {
  if (!options.junction_approach) return 0;
  return br.v * br.v / (2.0 * options.approach_decel_mps2) + br.v * options.Ts +
         options.foe_visibility_m;
}

// Brakes a branch that has chosen its way out so that it reaches its link's target point at
// most at the target speed; from there on it speeds up again (from a stop sign, after a halt).
void brakeForLink(const RoadMap& map, const RoadPredictionOptions& options, double t, Branch& br) {
  if (!options.junction_approach || br.next < 0 || br.approach_done) return;
  const LinkTarget target = linkTarget(map, options, br);
  const double to_point = map.lane(br.lane).length_m - target.before_line_m - br.s;
  const double b = options.approach_decel_mps2, Ts = options.Ts;
  if (to_point > 0) {
    // The speed from which one period's drive and then braking at b reach the point at the
    // target speed: v Ts + (v^2 - target^2) / (2 b) = to_point. Never 0 short of the point, so a
    // branch cannot halt before it. At most twice b (SUMO's emergency braking) per period: a
    // branch that chose its way out late (a short junction lane) cannot brake in time anyway.
    const double vt = target.speed_mps;
    // At the target speed itself the car may pass the point within the period.
    const double allowed =
        std::max(vt, -b * Ts + std::sqrt(b * b * Ts * Ts + vt * vt + 2.0 * b * to_point));
    if (br.v > allowed) {
      br.v = std::max(allowed, br.v - 2.0 * b * Ts);
      br.a = std::min(br.a, 0.0);
      br.launching = false;
      br.slowed = true;
    }
  }
  // Within a metre counts as there: braking to a stop would otherwise only ever close in on it.
  if (to_point - br.v * Ts <= 1.0) {
    br.approach_done = true;
    if (target.speed_mps <= 0) {
      // The halt at a stop sign: at the line (at most a metre and a period's drive on), for
      // stop_sign_wait_s, then the pull-away (move()'s end of a wait).
      br.s += std::max(0.0, to_point);
      br.v = br.a = 0;
      br.launching = false;
      br.go_at_s = t + options.stop_sign_wait_s;
      return;
    }
    if (br.slowed && target.link_bound) br.launching = true;
  }
}

// Whether a car reaching the end of `lane` towards `next` at chase time t, at speed v, must
// wait there, and until when.
bool mustWait(const RoadSignals* signals, const RoadPredictionOptions& options, int lane, int next,
              double t, double v, double* go_at) {
  if (!signals) return false;
  const SignalState state = signals->state(lane, next, t);
  // Yellow: the car passes when, at the onset, it was already closer to the line than its
  // braking distance v^2 / (2 b) (at constant speed: since < v / (2 b)).
  const bool stops = state.aspect == SignalAspect::Stop ||
                     (state.aspect == SignalAspect::Yellow &&
                      state.since_s >= v / (2.0 * options.yellow_decel_mps2));
  if (!stops) return false;
  *go_at = signals->nextGo(lane, next, t);
  return true;
}

// Branch `at`, with `weight`, standing at the end of its lane until go_at, then entering `next`.
Branch waitingAtLine(const RoadMap& map, const Branch& at, double weight, double go_at, int next) {
  Branch waiting = at;
  waiting.next = -1;
  waiting.approach_done = waiting.slowed = false;
  waiting.s = map.lane(at.lane).length_m;
  waiting.v = waiting.a = 0;
  waiting.weight = weight;
  waiting.go_at_s = go_at;
  waiting.hold_next = next;
  waiting.launching = false;
  return waiting;
}

// A car stopped at chase time t before the light `ahead`: when it may pull away (after green
// and the start wave of the queue in front of it), or never (kNever) when no light is known.
double stoppedGoAt(const RoadSignals* signals, const RoadPredictionOptions& options,
                   const LightAhead& ahead, double t) {
  if (!signals || ahead.lane < 0) return kNever;
  const double queue_s = ahead.to_line_m / options.start_wave_mps;
  const SignalState state = signals->state(ahead.lane, ahead.toward, t);
  switch (state.aspect) {
    case SignalAspect::Unknown:
      return kNever;
    case SignalAspect::Go:  // green for since_s already: the start wave is on its way
      return t + std::max(0.0, queue_s - state.since_s);
    default:
      return signals->nextGo(ahead.lane, ahead.toward, t) + queue_s;
  }
}

// The per-period decay of the acceleration of both kinds of driver.
struct Decays {
  double singer, free;
};

void move(const RoadMap& map, const RoadPredictionOptions& options, const Decays& decay, double t,
          Branch& br) {
  if (br.go_at_s > t) return;  // waiting
  if (br.go_at_s > -kNever) {
    br.go_at_s = -kNever;
    br.launching = true;
    br.a = 0;
    if (br.hold_next >= 0) {
      const RoadLane& at = map.lane(br.lane);
      br.from_road = fromRoadAfter(at, br.from_road);
      br.s -= at.length_m, br.lane = br.hold_next;
    }
    br.hold_next = -1;
  }
  // The car's own limit: the lane's times its speed factor (as SUMO drives it).
  const RoadLane& lane = map.lane(br.lane);
  const double limit = br.speed_factor * lane.speed_limit_mps;
  if (br.launching) {
    br.v += options.launch_accel_mps2 * options.Ts;
    if (br.v >= limit) {
      br.v = limit, br.launching = false;
      // Up to speed beyond the junction: done with the braking for it.
      if (!lane.internal) br.slowed = false;
    }
    brakeForLink(map, options, t, br);
    br.s += br.v * options.Ts;
    return;
  }
  const double cap = options.speed_limit_factor * lane.speed_limit_mps;
  br.v = std::max(0.0, br.v + br.a * options.Ts);
  // Over the limit (entering a slower lane or a turn): the driver brakes towards it.
  if (br.v > cap) br.v = cap + 0.5 * (br.v - cap), br.a = std::min(br.a, 0.0);
  // Free drivers' acceleration settles on the free-road one towards the car's own limit on this
  // lane (as the filter's free-flow model has it), the others' on 0.
  const double a_max = options.free_flow.accel_mps2;
  const double free_target = std::max(-a_max, freeRoadAcceleration(a_max, br.v, limit));
  br.a = br.free_flow * (free_target + (br.a - free_target) * decay.free) +
         (1.0 - br.free_flow) * br.a * decay.singer;
  brakeForLink(map, options, t, br);
  br.s += br.v * options.Ts;
}

// The branch a start begins as. A car stopped, or so slow that it is in a queue (the filter sees
// a pull-away seconds late), in front of a known light waits for green and for the queue ahead
// of it (at the line, when its hypothesis has crossed into the junction ahead of it: lightAhead).
Branch startBranch(const RoadMap& map, const RoadSignals* signals,
                   const RoadPredictionOptions& options, const RoadPredictionStart& start,
                   double weight) {
  Branch br{start.lane,
            start.s,
            start.stopped ? 0.0 : std::max(0.0, start.v),
            start.stopped ? 0.0 : start.a,
            weight,
            start.from_road};
  br.free_flow = std::clamp(start.free_flow, 0.0, 1.0);
  // Not past the cap on every lane (move()), which a pull-away would cross.
  br.speed_factor = std::isfinite(start.speed_factor)
                        ? std::clamp(start.speed_factor, 0.1, options.speed_limit_factor)
                        : 1.0;
  if (signals && (start.stopped || start.v < options.queue_speed_mps)) {
    const LightAhead ahead = lightAhead(map, *signals, start.lane, start.s);
    const double go_at = stoppedGoAt(signals, options, ahead, start.t_s);
    if (go_at < kNever) {
      br.go_at_s = go_at, br.a = 0, br.v = 0;
      if (ahead.lane != br.lane) br.from_road = -1;  // not known for the lane of the line
      br.lane = ahead.lane, br.s = map.lane(ahead.lane).length_m - ahead.to_line_m;
    }
  }
  return br;
}

}  // namespace

void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadSignals* signals, const RoadPredictionStart& start,
                      const RoadPredictionOptions& options,
                      Eigen::Ref<Eigen::Matrix2Xd> positions) {
  predictAlongRoad(map, hypotheses, signals, &start, 1, options, positions);
}

void predictAlongRoad(const RoadMap& map, const RoadHypotheses& hypotheses,
                      const RoadSignals* signals, const RoadPredictionStart* starts, int count_in,
                      const RoadPredictionOptions& options,
                      Eigen::Ref<Eigen::Matrix2Xd> positions) {
  const int n_starts = std::clamp(count_in, 1, kMaxPredictionStarts);
  Branch branches[kMaxBranches];
  double start_total = 0;
  for (int i = 0; i < n_starts; ++i) start_total += std::max(0.0, starts[i].weight);
  // Weights that say nothing (all 0, or not finite): every start alike.
  const bool weighted = std::isfinite(start_total) && start_total > 0;
  int count = 0;
  // The starts' lateral offsets by their weights (fading out).
  Eigen::Vector2d offset(0, 0);
  for (int i = 0; i < n_starts; ++i) {
    const double w = weighted ? std::max(0.0, starts[i].weight) / start_total : 1.0 / n_starts;
    if (!(w > 0)) continue;
    branches[count++] = startBranch(map, signals, options, starts[i], w);
    offset += w * starts[i].offset;
  }
  const double t0 = starts[0].t_s;
  const Decays decay{std::exp(-options.alpha * options.Ts),
                     std::exp(-options.free_flow.alpha * options.Ts)};
  const double offset_decay = std::exp(-options.Ts / options.offset_decay_s);
  // A branch that has not yet chosen its way out at its lane's end does so where it would begin
  // to brake for it (RoadPredictionOptions::junction_approach; else once over the line): the
  // likeliest way continues it and, with the mixture on, the others become branches of their
  // own while there is room (without room their weight stays with it). False when it has not
  // chosen (not there yet, or a dead end: pointAt extends the lane's last segment).
  auto chooseWayOut = [&](Branch& br) {
    if (br.s <= map.lane(br.lane).length_m - commitDistance(options, br)) return false;
    int next[kMaxTurnSuccessors];
    double weight[kMaxTurnSuccessors];
    const int n = successorWeights(map, hypotheses, br.lane, options.turn_sigma_rad,
                                   kMaxTurnSuccessors, next, weight, br.from_road);
    if (n == 0) return false;
    int best = 0;
    for (int i = 1; i < n; ++i)
      if (weight[i] > weight[best]) best = i;
    double spawned = 0;
    for (int i = 0; i < n && options.branch_mixture; ++i) {
      if (i == best || count >= kMaxBranches) continue;
      // The same car on another way: everything but where it goes and its weight.
      Branch spawn = br;
      spawn.next = next[i];
      spawn.weight *= weight[i];
      branches[count++] = spawn;
      spawned += weight[i];
    }
    br.weight *= 1.0 - spawned;
    br.next = next[best];
    return true;
  };
  for (Eigen::Index k = 0; k < positions.cols(); ++k) {
    const double t = t0 + static_cast<double>(k) * options.Ts;
    if (k > 0) {
      offset *= offset_decay;
      // Ways out chosen before the move, so that a branch starting (or spawned) close to the line
      // brakes for its link in this period already (a no-op without the junction approach: a
      // branch is over its line only after a move).
      for (int b = 0, n = count; b < n; ++b)
        if (branches[b].hold_next < 0 && branches[b].next < 0) chooseWayOut(branches[b]);
      for (int b = 0; b < count; ++b) move(map, options, decay, t, branches[b]);
      // Lane ends, for the branches spawned here too (count grows inside the loop).
      for (int b = 0; b < count; ++b) {
        Branch& br = branches[b];
        while (br.hold_next < 0) {
          const RoadLane& ending = map.lane(br.lane);
          const double length = ending.length_m;
          if (br.next < 0 && !chooseWayOut(br)) break;
          if (br.s <= length) break;
          // Over the line. A branch whose light says wait stays there.
          double go_at = 0;
          if (mustWait(signals, options, br.lane, br.next, t, br.v, &go_at)) {
            br = waitingAtLine(map, br, br.weight, go_at, br.next);
            break;
          }
          br.from_road = fromRoadAfter(ending, br.from_road);
          br.s -= length;
          br.lane = br.next;
          br.next = -1;
          br.approach_done = false;
          // It braked for the junction: it speeds up again beyond it.
          if (br.slowed) br.launching = true;
        }
      }
    }
    Eigen::Vector2d sum(0, 0);
    double total = 0;
    for (int b = 0; b < count; ++b) {
      sum += branches[b].weight * map.pointAt(branches[b].lane, branches[b].s).position;
      total += branches[b].weight;
    }
    positions.col(k) = sum / total + offset;
  }
}

}  // namespace standoff::tracking
