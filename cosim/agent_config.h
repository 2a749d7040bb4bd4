#pragma once
// The options of one UAV agent: its slot, its team, and the options of each module it runs.
#include <functional>
#include <memory>

#include "cosim/tracker_model.h"
#include "guidance/lvfg.h"
#include "guidance/nmpc_options.h"
#include "guidance/uav_model.h"
#include "tracking/ekf.h"
#include "tracking/radar.h"
#include "tracking/road_map.h"
#include "tracking/road_signals.h"
#include "tracking/road_tracker.h"

namespace standoff::cosim {

// The guidance laws the registry (cosim/law_registry.h) knows; the key of a law's registration.
// External is a law from outside the registry (a Python callable, python/), flown under its own
// name through AgentConfig::law_factory.
enum class Law { Nmpc, Lvfg, External };
const char* lawName(Law law);

class GuidanceLaw;
struct AgentConfig;
using LawFactory = std::function<std::unique_ptr<GuidanceLaw>(const AgentConfig&)>;

struct AgentConfig {
  Law law = Law::Nmpc;
  LawFactory law_factory;                       // makes the law when law is External
  TrackerModel tracker = TrackerModel::Singer;  // the target estimator (cosim/tracker_registry.h)
  // The run's road network as the road tracker sees it; shared by every agent of every team
  // (read-only). Null unless the tracker is road.
  std::shared_ptr<const tracking::RoadMap> road_map;
  // Its fixed-time traffic lights (tracking.signals); null when none is known.
  std::shared_ptr<const tracking::RoadSignals> road_signals;
  // The road tracker's options from the scenario's tracking section (its off-road mode is
  // `ekf` below, set by the registry).
  tracking::RoadTrackerOptions road_tracker;
  int id = 0;  // slot number; slots are numbered counter-clockwise round the circle
  int team_size = 2;
  int timeout_steps = 6;  // a partner silent for more control steps is taken as lost
  tracking::EkfOptions ekf;
  tracking::RadarOptions radar;
  bool fusion = true;
  guidance::NmpcOptions nmpc;
  guidance::LvfgOptions lvfg;
  guidance::AircraftLimits limits;
  guidance::UavDynamics dynamics;
  int truth_substeps = 10;
  // The aircraft's own wind estimate (guidance/wind_estimator.h) and whether the law uses it.
  double wind_estimate_tau_s = 10;
  bool wind_compensation = true;
  // Per control step, how much of a gust is still there (exp(-Ts v0 / L_u) at uav.altitude_m).
  double gust_decay = 0.0;
  bool wind_phase_relief = true;  // wind.phase_relief
  double altitude_m = 150.0;      // the aircraft's altitude, for the line of sight to the car

  // The control period. It has no field of its own: agentConfig() sets every module's period
  // (the EKF's, the NMPC's) from the scenario's one control.Ts.
  double Ts() const { return ekf.Ts; }
};

}  // namespace standoff::cosim
