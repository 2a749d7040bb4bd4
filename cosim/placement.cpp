#include "cosim/placement.h"

#include <cmath>
#include <random>

namespace standoff::cosim {

std::vector<guidance::UavState> initialPlacement(const Eigen::Vector2d& target, const Scenario& s,
                                                 uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const PlacementOptions& p = s.placement;
  const int n = s.uav.count;
  const double min_gap = p.min_phase_gap_deg * M_PI / 180.0;
  // Gaps: the minimum each, plus a random share of what is left of the full turn.
  std::vector<double> share(n);
  double total = 0;
  for (double& w : share) total += (w = 0.05 + unit(rng));
  double theta = 2 * M_PI * unit(rng);
  std::vector<guidance::UavState> team;
  for (int i = 0; i < n; ++i) {
    const double range = s.standoff.rd * (p.min_range_factor +
                                          (p.max_range_factor - p.min_range_factor) * unit(rng));
    const double heading = M_PI * (2 * unit(rng) - 1);
    guidance::UavState x;
    x << target.x() + range * std::cos(theta), target.y() + range * std::sin(theta), heading,
        s.uav.v0, 0.0;
    team.push_back(x);
    theta += min_gap + (2 * M_PI - n * min_gap) * share[i] / total;
  }
  return team;
}

}  // namespace standoff::cosim
