#include "cosim/placement.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cosim/metrics.h"

namespace standoff::cosim {
namespace {

TEST(Placement, UavsStartOutsideTheCircleInCounterClockwiseSlotsWithMinimumGap) {
  for (int n : {2, 3, 4}) {
    Scenario s;
    s.uav.count = n;
    s.placement.min_phase_gap_deg = 40;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const Eigen::Vector2d target(100, -50);
      const auto team = initialPlacement(target, s, seed);
      ASSERT_EQ(static_cast<int>(team.size()), n);
      double total = 0;
      for (int i = 0; i < n; ++i) {
        const double r = (team[i].head<2>() - target).norm();
        EXPECT_GE(r, s.standoff.rd * s.placement.min_range_factor - 1e-9);
        EXPECT_LE(r, s.standoff.rd * s.placement.max_range_factor + 1e-9);
        const double gap = slotGap(target, team[i].head<2>(), team[(i + 1) % n].head<2>());
        EXPECT_GE(gap, 40 * M_PI / 180 - 1e-9);
        total += gap;
        EXPECT_DOUBLE_EQ(team[i](3), s.uav.v0);
      }
      EXPECT_NEAR(total, 2 * M_PI, 1e-9);  // slots go once round, counter-clockwise
    }
  }
}

TEST(Placement, IsDeterministicPerSeed) {
  Scenario s;
  EXPECT_EQ(initialPlacement({0, 0}, s, 5)[1], initialPlacement({0, 0}, s, 5)[1]);
  EXPECT_NE(initialPlacement({0, 0}, s, 5)[1], initialPlacement({0, 0}, s, 6)[1]);
}

}  // namespace
}  // namespace standoff::cosim
