#pragma once
// The scenario sections the estimator reads (target_model, radar, ekf, fusion), each with its
// keys declared once (options/option_keys.h). They hold what the scenario says for the whole team;
// the per-UAV runtime options (EkfOptions, RadarOptions) are built from them in one place,
// cosim's agentConfig().
#include <string>
#include <vector>

#include "options/option_keys.h"

namespace standoff::tracking {

// The Singer target model the EKF assumes (Table 1).
struct TargetModelSection {
  static constexpr const char* kSection = "target_model";
  double alpha = 0.6;     // manoeuvre rate 1/tau, 1/s
  double sigma_a = 0.66;  // acceleration standard deviation, m/s^2

  static const std::vector<options::Key<TargetModelSection>>& keys() {
    using S = TargetModelSection;
    static const std::vector<options::Key<S>> k = {
        {"alpha", &S::alpha, options::leftOpen(0, 100), "Singer correlation, 1/s"},
        {"sigma_a", &S::sigma_a, options::leftOpen(0, 100), "Singer acceleration sigma, m/s^2"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// The radars, one entry per UAV slot (eqs. 67-68); a team larger than a list reuses it cyclically.
struct RadarSection {
  static constexpr const char* kSection = "radar";
  std::vector<double> sigma_r_m{5.0, 7.5};
  std::vector<double> sigma_phi_deg{3.5, 2.0};
  double max_range_m = 0;  // 0 = unlimited
  double detection_probability = 1.0;
  // Buildings hide the car (tracking/line_of_sight.h); where they come from is the inputs'.
  bool occlusion = false;
  double building_height_m = 10.0;  // for a building that gives no height

  static const std::vector<options::Key<RadarSection>>& keys() {
    using S = RadarSection;
    static const std::vector<options::Key<S>> k = {
        {"sigma_r_m", &S::sigma_r_m, options::leftOpen(0, 1e4), "range noise per UAV, m"},
        {"sigma_phi_deg", &S::sigma_phi_deg, options::leftOpen(0, 90),
         "azimuth noise per UAV, deg"},
        {"max_range_m", &S::max_range_m, options::atLeast(0), "0 = unlimited"},
        {"detection_probability", &S::detection_probability, options::leftOpen(0, 1),
         "probability that a target within range is detected"},
        {"occlusion", &S::occlusion,
         "buildings block the line of sight (from --osm, the .sumocfg's polygons, or generated "
         "blocks)"},
        {"building_height_m", &S::building_height_m, options::leftOpen(0, 1000),
         "height of a building whose data give none (OSM: building:levels x 3 m first), m"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// The EKF's prior and gate; its period and target model come from control and target_model.
struct EkfSection {
  static constexpr const char* kSection = "ekf";
  double init_velocity_sigma_mps = 10;
  double init_acceleration_sigma_mps2 = 2;
  double gate_probability = 0;  // 0 = no gate; else e.g. 0.9999

  static const std::vector<options::Key<EkfSection>>& keys() {
    using S = EkfSection;
    static const std::vector<options::Key<S>> k = {
        {"init_velocity_sigma_mps", &S::init_velocity_sigma_mps, options::leftOpen(0, 1e3),
         "prior sigma of each velocity component, m/s"},
        {"init_acceleration_sigma_mps2", &S::init_acceleration_sigma_mps2,
         options::leftOpen(0, 1e3), "prior sigma of each acceleration component, m/s^2"},
        // 1 would be an infinite chi-square gate: "no gate" is spelt 0.
        {"gate_probability", &S::gate_probability, options::rightOpen(0, 1),
         "0 = no gate; else below 1"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

// Fusion of own and partner tracks: true = fuse (the paper), false = own EKF only.
struct FusionSection {
  static constexpr const char* kSection = "fusion";
  bool enabled = true;

  static const std::vector<options::Key<FusionSection>>& keys() {
    using S = FusionSection;
    static const std::vector<options::Key<S>> k = {
        {"enabled", &S::enabled, "fuse own and partner tracks (false: own EKF only)"},
    };
    return k;
  }
  void validate() const { options::checkRanges(*this); }
};

}  // namespace standoff::tracking
