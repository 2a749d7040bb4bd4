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

// The loop as an object, so that a caller outside it (the Python environment, python/) can
// hand a law its command between the two halves of a step. A step is perceive() then
// finishStep(); runChaseLoop is exactly that, repeated.
class ChaseLoop {
 public:
  // Starts from the source's current truth (the source has been started). The source, the
  // teams and the observers must outlive the loop (the list of observers is copied).
  ChaseLoop(TrafficSource& source, std::vector<Team>& teams, const ChaseLoopOptions& options,
            const std::vector<ChaseObserver*>& observers);

  // Every team senses, exchanges and fuses at the current step (Team::perceive). Throws
  // Interrupted when options.interrupted says so.
  void perceive();
  // Every law decides, the observers see the step, and then, unless the chase ends with it, the
  // aircraft fly and the traffic advances one period. Returns false once the chase has ended
  // (result().end_reason says why). Throws SimulationError when a state becomes NaN/infinite.
  bool finishStep();

  // The current step is the chase's last: finishStep() will end the chase after it.
  bool finalStep() const;
  int step() const { return step_; }
  const TargetTruth& truth() const { return truth_; }
  const ChaseLoopResult& result() const { return result_; }

 private:
  TrafficSource& source_;
  std::vector<Team>& teams_;
  ChaseLoopOptions options_;
  std::vector<ChaseObserver*> observers_;
  // Sized once: the loop itself allocates nothing per step.
  std::vector<std::vector<UavSample>> samples_;
  std::vector<LawStep> laws_;
  TargetTruth truth_;
  int step_ = 0;
  ChaseLoopResult result_;
};

// Runs control steps from the source's current truth (the source has been started) until the
// duration or the end of the drive. Throws SimulationError when a state becomes NaN/infinite.
ChaseLoopResult runChaseLoop(TrafficSource& source, std::vector<Team>& teams,
                             const ChaseLoopOptions& options,
                             const std::vector<ChaseObserver*>& observers);

}  // namespace standoff::cosim
