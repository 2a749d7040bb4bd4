// Failure modes of the road tracker seen on SUMO drives (issue 12), rebuilt on synthetic roads:
// the fused track must stay consistent (position NEES near 2, far from the 100-260 seen there)
// where the tracker used to be sure of the wrong lane or position.
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "tracking/consistency_statistics.h"
#include "tracking/orbiting_uavs.h"
#include "tracking/radar.h"
#include "tracking/road_drive_comparison.h"
#include "tracking/road_tracker.h"

namespace standoff::tracking {
namespace {

using test::PathDrive;

using test::positionNees;

struct FusedStatistics {
  double mean_nees = 0;
  double rmse = 0;
  int steps = 0;
};

// Two UAVs at 500 m, 90 degrees apart, with the paper's radars; the statistics of UAV 1's fused
// track over the steps from `from_step` on, over `runs` runs.
FusedStatistics fusedFrom(const std::shared_ptr<const RoadMap>& map, PathDrive& drive, int steps,
                          int from_step, int runs, const RoadTrackerOptions& options = {}) {
  FusedStatistics s;
  double se = 0;
  for (int run = 0; run < runs; ++run) {
    drive.sample(options.off_road.Ts, steps, 0.0);
    Radar radar1(test::paperRadar(0), 300 + 2 * run), radar2(test::paperRadar(1), 301 + 2 * run);
    RoadTracker road1(map, options, 1), road2(map, options, 1);
    const double theta0 = 0.9 * run;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d target = drive.truth[k];
      const auto [uav1, uav2] = test::orbitingUavs(target, theta0, options.off_road.Ts, k);
      road1.step(radar1.sample(target, uav1), uav1, radar1.noiseCovariance());
      road2.step(radar2.sample(target, uav2), uav2, radar2.noiseCovariance());
      if (k < from_step || !road1.hasTrack() || !road2.hasTrack()) continue;
      road1.clearPartners();
      road1.addPartner(road2.localTrack(), 0);
      Track fused;
      road1.fuse(fused);
      s.mean_nees += positionNees(fused, target);
      se += (positionOf(fused.x) - target).squaredNorm();
      ++s.steps;
    }
  }
  if (s.steps > 0) {
    s.mean_nees /= s.steps;
    s.rmse = std::sqrt(se / s.steps);
  }
  std::printf("    fused position NEES %.2f, RMSE %.2f m over %d steps\n", s.mean_nees, s.rmse,
              s.steps);
  return s;
}

// A one-way road of two lanes 3.2 m apart ("right" at y = 0, "left" at y = 3.2, both east).
std::shared_ptr<const RoadMap> twoLaneMap() {
  return test::buildMap(
      {test::makeLane("e_0", {{0, 0}, {4000, 0}}), test::makeLane("e_1", {{0, 3.2}, {4000, 3.2}})},
      {});
}

// 150 s on the right lane (long enough for the radars to rule the left lane out), a lane
// change over 40 m, then on along the left lane.
PathDrive laneChangeDrive() {
  return PathDrive({{{{0, 0}, {1800, 0}, {1840, 3.2}, {4000, 3.2}}}},
                   [](double, double) { return 12.0; });
}

TEST(RoadTrackerFailureModes, AfterALaneChangeTheFusedTrackStaysConsistent) {
  auto map = twoLaneMap();
  PathDrive drive = laneChangeDrive();
  // From 10 s after the change (the car is at 1840 m at ~153 s) to 100 s later.
  const FusedStatistics s = fusedFrom(map, drive, 500, 326, 4);
  ASSERT_GT(s.steps, 500);
  ::testing::Test::RecordProperty("fused_nees", std::to_string(s.mean_nees));
  // Without lane changes: NEES 10.6, RMSE 4.2 m (sure of the right lane, 3.2 m off).
  EXPECT_LT(s.mean_nees, 4.0);
  EXPECT_LT(s.rmse, 3.5);
}

// Seen at a junction and behind a stop line: one UAV's tracker sure of one branch, its partner's
// sure of another 25 m away. Fused as two views of one Gaussian they gave a point between the
// branches with a covariance of ~1 m^2 (NEES ~200 against the car on either branch).
TEST(RoadTrackerFailureModes, APartnerOnAnotherBranchWidensTheFusedTrackToCoverBoth) {
  auto map = test::junctionMap();
  RoadTracker tracker(map, RoadTrackerOptions{}, 1);
  Radar radar(test::paperRadar(0), 77);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d car(-400.0 + 12.0 * 0.5 * k, 0.0);
    const Eigen::Vector2d uav = car + Eigen::Vector2d(0, 500);
    tracker.step(radar.sample(car, uav), uav, radar.noiseCovariance());
  }
  const Track own = tracker.localTrack();
  Track other = own;
  other.x(kPosX) -= 15.0;
  other.x(kPosY) += 20.0;
  tracker.clearPartners();
  tracker.addPartner(other, 0);
  Track fused;
  ASSERT_TRUE(tracker.fuse(fused));
  const double to_own = positionNees(fused, positionOf(own.x));
  const double to_other = positionNees(fused, positionOf(other.x));
  std::printf("    NEES of the fused track against ours %.1f, against the partner's %.1f\n", to_own,
              to_other);
  // Without the disagreement gate: 107 against both.
  EXPECT_LT(to_own, 9.0);
  EXPECT_LT(to_other, 9.0);
}

// A partner that agrees is fused as before: the result is tighter than either track.
TEST(RoadTrackerFailureModes, AnAgreeingPartnerIsStillFused) {
  auto map = test::straightMap();
  RoadTracker tracker(map, RoadTrackerOptions{}, 1);
  Radar radar(test::paperRadar(0), 78);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector2d car(100.0 + 12.0 * 0.5 * k, 0.0);
    const Eigen::Vector2d uav = car + Eigen::Vector2d(0, 500);
    tracker.step(radar.sample(car, uav), uav, radar.noiseCovariance());
  }
  const Track own = tracker.localTrack();
  Track other = own;
  other.x(kPosX) += 1.0;
  tracker.clearPartners();
  tracker.addPartner(other, 0);
  Track fused;
  ASSERT_TRUE(tracker.fuse(fused));
  EXPECT_LT(fused.P(kPosX, kPosX), own.P(kPosX, kPosX));
}

}  // namespace
}  // namespace standoff::tracking
