#pragma once
// The one control loop of standoff: traffic -> radars -> agents -> link -> aircraft, for every
// guidance law's team on the same drive. `standoff run` and the team tests drive this same
// function (with SUMO, a recorded trajectory or a scripted car as the traffic source); what is
// made of each step (metrics, the record, the video, progress) is the observers' business, in the
// spirit of Stone Soup's trackers that metrics consume from outside.
#include <functional>
#include <string>
#include <vector>

#include "cosim/metrics.h"
#include "cosim/team.h"
#include "cosim/traffic_source.h"

namespace standoff::cosim {

// One law's team at one control step, after its decisions and before it flies.
struct LawStep {
  const Team& team;
  const std::vector<AgentDecision>& decisions;
  const std::vector<UavSample>& samples;  // the UAVs as the metrics see them
};

struct ChaseStep {
  int step = 0;  // control step index; t = step * Ts
  const TargetTruth& truth;
  const std::vector<LawStep>& laws;  // in the order of the teams
  // The other vehicles near the target (TrafficSource::nearbyVehicles).
  const std::vector<NearbyVehicle>& traffic;
  const std::vector<NearbySignal>& signals;  // TrafficSource::nearbySignals
};

class ChaseObserver {
 public:
  virtual ~ChaseObserver() = default;
  // Called once per control step, every law decided; may throw to end the run.
  virtual void onStep(const ChaseStep& step) = 0;
};

struct ChaseLoopOptions {
  double Ts = 0.5;
  double duration_s = 600;
  // Polled once per step; true ends the run with Interrupted (cosim/errors.h).
  std::function<bool()> interrupted;
};

struct ChaseLoopResult {
  TargetTruth last;                     // the truth of the last control step
  std::string end_reason = "duration";  // duration | arrived | teleported
  double traffic_s = 0;                 // wall time spent advancing the traffic
  double guidance_s = 0;                // wall time of the guidance computations
};

// Runs control steps from the source's current truth (the source has been started) until the
// duration or the end of the drive. Throws SimulationError when a state becomes NaN/infinite.
ChaseLoopResult runChaseLoop(TrafficSource& source, std::vector<Team>& teams,
                             const ChaseLoopOptions& options,
                             const std::vector<ChaseObserver*>& observers);

}  // namespace standoff::cosim
