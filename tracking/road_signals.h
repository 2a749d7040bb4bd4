#pragma once
// The traffic lights of the road map as the trackers see them: fixed-time signal programs and
// which lane-to-successor link each one controls. Plain data, no SUMO (cosim reads the programs
// that run from the simulation once the target has departed).
//
// Why a tracker may know them: a car stopped at a red light, or braking towards one, is the
// largest error of a road prediction that assumes it drives on (27-43 % of a chase in SUMO is
// standing still). Fixed-time plans are public facts of a road network, as a map is, and
// connected junctions broadcast their phases (SAE J2735 SPaT); a program whose phases depend on
// the traffic (actuated, delay-based) cannot be known in advance and is left out, so its links
// read as unknown and the prediction treats them as it treats a junction without a light.
#include <string>
#include <vector>

#include "tracking/road_map.h"

namespace standoff::tracking {

struct SignalPhase {
  double duration_s = 0;  // > 0
  std::string state;      // one SUMO signal character per link: r y G g s u o O
};

// A fixed-time program as it stood at chase time 0: the phase it was in and how long that phase
// still lasted. From there it cycles through its phases in order.
struct SignalProgram {
  std::string id;  // the light's id, for messages
  std::vector<SignalPhase> phases;
  int phase_at_start = 0;
  double remaining_at_start_s = 0;  // in (0, phases[phase_at_start].duration_s]
};

// What a link lets a car do at an instant.
enum class SignalAspect {
  Unknown,  // no light, or one whose program is not fixed-time
  Go,       // green (G, g), off (o, O), right turn on red (s)
  Yellow,   // y: a car that can no longer stop in time passes
  Stop,     // r, u (red-yellow)
};

struct SignalState {
  SignalAspect aspect = SignalAspect::Unknown;
  double since_s = 0;  // how long the link has shown this aspect's phase (for yellow)
};

class RoadSignals {
 public:
  explicit RoadSignals(int lane_count = 0) : links_(lane_count) {}

  // Adds a program and returns its index. Throws std::invalid_argument naming the light when it
  // has no phase, a phase of non-positive or non-finite duration, a start phase out of range or
  // a remaining time outside (0, duration].
  int addProgram(SignalProgram program);
  // The link `link_index` of `program` controls the move from lane `from` to its successor
  // `next` (a successor in the map, or the call throws std::invalid_argument).
  void control(const RoadMap& map, int from, int next, int program, int link_index);

  bool empty() const { return programs_.empty(); }
  int programCount() const { return static_cast<int>(programs_.size()); }
  // True when some link out of `lane` has a known program.
  bool controlsLaneEnd(int lane) const {
    return lane >= 0 && lane < static_cast<int>(links_.size()) && !links_[lane].empty();
  }
  // What the link from `from` to `next` shows at chase time t >= 0 (Unknown when no program
  // controls it). Allocates nothing.
  SignalState state(int from, int next, double t) const;
  // The first chase time >= t at which the link from `from` to `next` shows Go (t itself when
  // it shows Go or Unknown then; infinity when it never does).
  double nextGo(int from, int next, double t) const;

 private:
  struct Link {
    int next, program, index;
  };
  struct PhaseAt {
    int phase;
    double since_s;  // into that phase
  };
  const Link* find(int from, int next) const;
  PhaseAt phaseAt(int program, double t) const;
  SignalAspect aspectIn(const Link& link, int phase) const;

  std::vector<SignalProgram> programs_;
  std::vector<double> cycle_s_;
  std::vector<std::vector<Link>> links_;  // per lane of the map
};

// The light in front of a car at arc position s of `lane`: the lane whose end it waits at, the
// successor it heads for (the straightest, the turn prior's likeliest: turn_prior.h) and the
// distance to the line; lane = -1 when no known program controls it. A car whose estimate has
// crossed into a junction's internal lane by less than near_line_m (the filter lags a braking car,
// and radar returns do not place it to better than ~10 m along the road) counts as waiting at the
// line of the way into that lane. Allocates nothing.
struct LightAhead {
  int lane = -1, toward = -1;
  double to_line_m = 0;
};
LightAhead lightAhead(const RoadMap& map, const RoadSignals& signals, int lane, double s,
                      double near_line_m = 10.0);

}  // namespace standoff::tracking
