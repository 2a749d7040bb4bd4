#pragma once
// What one panel shows at one video frame: the state of one guidance law's chase, already
// interpolated to the frame's time. Plain data, so it can be built from live steps or a recording.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace standoff::render {

struct UavScene {
  int index = 0;
  Eigen::Vector2d position{0, 0};
  double heading = 0;  // rad from the x axis
  bool lost = false;
  bool measured = false;  // a radar detection arrived at the latest control step
  bool blocked = false;   // a building hid the target from that look (radar.occlusion)
  double standoff_error_m = 0;
  std::vector<Eigen::Vector2d> trail;  // oldest first, ending at `position`
};

// Another vehicle near the target (the run's traffic.csv).
struct VehicleScene {
  Eigen::Vector2d position{0, 0};  // centre
  double heading = 0;              // rad from the x axis
  double length_m = 5;
};

// One link of a traffic light near the target: where its path through the junction starts, and
// the character SUMO shows for it (r, y, g, G, s, u, o, O).
struct SignalScene {
  Eigen::Vector2d position{0, 0};
  char state = 'O';
};

struct PanelScene {
  std::string law;  // "nmpc", "lvfg", ...
  double t = 0;     // simulated time, s
  Eigen::Vector2d target_position{0, 0};
  Eigen::Vector2d target_velocity{0, 0};
  double target_heading = 0;  // rad from the x axis
  Eigen::Vector2d estimate{0, 0};
  Eigen::Matrix2d estimate_covariance = Eigen::Matrix2d::Zero();
  double standoff_radius_m = 500;  // r_d, drawn around the ESTIMATED target
  double phase_deg = 0;
  std::vector<UavScene> uavs;
  std::vector<VehicleScene> traffic;
  std::vector<SignalScene> signals;
  std::string caption;  // what the video is of: network, seed, scenario, law ("" for none)
};

}  // namespace standoff::render
