#pragma once
// DIR/sumo/fcd.xml: the chase in SUMO's floating car data format (<fcd-export>, one <timestep>
// per control step), so that sumolib, SUMO's trajectory plotting tools (plot_trajectories.py)
// and sumo-gui's trajectory view read it as they read SUMO's own --fcd-output. It holds the
// target under its SUMO id and every UAV still flying as "<law>.uav<slot>" (type "uav").
// Positions are SUMO network coordinates as SUMO writes them: a vehicle's x, y is its front
// bumper (the target's, from its centre and length; a UAV is a point), its angle navigational
// degrees (0 = north, clockwise), time the SUMO time under which SUMO's own --fcd-output lists
// the same state (the chase's t plus the target's departure, less one SUMO step: SUMO labels the
// state after a step with the step's start).
#include <ostream>
#include <string>

#include "cosim/chase_loop.h"

namespace standoff::cosim {

class FcdObserver : public ChaseObserver {
 public:
  // Writes the header at once; `sumo_time_at_start` is the time label of chase time 0.
  FcdObserver(std::ostream& out, std::string target_id, double sumo_time_at_start);
  void onStep(const ChaseStep& step) override;
  // Closes <fcd-export>; the stream is the caller's to flush and check.
  void finish();

 private:
  void vehicle(const char* id, const char* type, double x, double y, double heading_rad,
               double speed_mps);

  std::ostream& out_;
  std::string target_id_;  // XML-escaped
  double t0_;
  char line_[512];
};

}  // namespace standoff::cosim
