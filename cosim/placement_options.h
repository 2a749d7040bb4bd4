#pragma once
// The scenario's placement section: where the team starts (cosim/placement.h), with its keys
// declared once (options/option_keys.h).
#include <vector>

#include "options/option_keys.h"

namespace standoff::cosim {

// Each UAV at a random phase, outside the standoff circle.
struct PlacementOptions {
  static constexpr const char* kSection = "placement";
  double min_range_factor = 1.4;  // x rd
  double max_range_factor = 2.2;  // x rd
  double min_phase_gap_deg = 60;  // between any two UAVs

  static const std::vector<options::Key<PlacementOptions>>& keys() {
    using S = PlacementOptions;
    static const std::vector<options::Key<S>> k = {
        {"min_range_factor", &S::min_range_factor, options::leftOpen(0, 100), "x standoff.rd"},
        {"max_range_factor", &S::max_range_factor, options::leftOpen(0, 100), "x standoff.rd"},
        {"min_phase_gap_deg", &S::min_phase_gap_deg, options::closed(0, 180),
         "between any two UAVs, deg"},
    };
    return k;
  }
  void validate() const {
    options::checkRanges(*this);
    if (max_range_factor < min_range_factor)
      throw options::OptionError(
          "'placement.max_range_factor' is below placement.min_range_factor");
  }
};

}  // namespace standoff::cosim
