// RoadTracker's step(), fuse() and predictPositions() must not touch the heap, through splits
// at a junction (with a traffic light), merges, pruning and missed returns. malloc_counter.h
// interposes malloc for the whole executable, so this is its own test program.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "tracking/radar.h"
#include "tracking/road_scenarios.h"
#include "tracking/road_tracker.h"
// Last: it redeclares malloc and friends after the standard and Eigen headers declared them.
#include "support/malloc_counter.h"

namespace standoff::tracking {
namespace {

TEST(RoadTrackerAllocation, StepFuseAndPredictDoNotAllocate) {
  auto map = test::junctionMap();
  test::PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}},
                        [](double, double) { return 10.0; });
  drive.sample(0.5, 300, 0.5);
  RadarOptions options;
  options.detection_probability = 0.8;
  Radar radar1(options, 1), radar2(options, 2);
  // tracker1 knows a light at the junction, so its predictions wait at red lines too.
  auto signals = std::make_shared<RoadSignals>(map->laneCount());
  const int light = signals->addProgram({"j", {{6, "rrr"}, {2, "yyy"}, {8, "GGG"}}, 0, 3});
  const int in = map->findLane("in");
  for (int i = 0; i < 3; ++i) signals->control(*map, in, map->lane(in).successors[i], light, i);
  RoadTracker tracker1(map, RoadTrackerOptions{}, 1, signals);
  RoadTracker tracker2(map, RoadTrackerOptions{}, 1);
  Eigen::Matrix2Xd positions(2, 21);
  Track fused;
  auto stepBoth = [&](int k) {
    const Eigen::Vector2d target = drive.truth[k];
    const Eigen::Vector2d uav1 =
        target + Eigen::Vector2d(500.0 * std::cos(0.04 * k), 500.0 * std::sin(0.04 * k));
    const Eigen::Vector2d uav2 =
        target + Eigen::Vector2d(-500.0 * std::sin(0.04 * k), 500.0 * std::cos(0.04 * k));
    const std::optional<Measurement> z1 = radar1.sample(target, uav1);
    const std::optional<Measurement> z2 = radar2.sample(target, uav2);
    tracker1.step(z1, uav1, radar1.noiseCovariance());
    tracker2.step(z2, uav2, radar2.noiseCovariance());
    tracker1.clearPartners();
    tracker1.addPartner(tracker2.localTrack(), 1);
    tracker1.fuse(fused);
    tracker1.predictPositions(fused.x, positions);
  };
  for (int k = 0; k < 5; ++k) stepBoth(k);
  const long before = standoff::test::allocationCount();
  int splits = 0;
  for (int k = 5; k < 300; ++k) {
    stepBoth(k);
    splits += tracker1.hypotheses().size() > 1 ? 1 : 0;
  }
  EXPECT_EQ(standoff::test::allocationCount() - before, 0);
  EXPECT_GT(splits, 0) << "the drive should pass the junction's split";
}

TEST(RoadTrackerAllocation, CounterSeesHeapAllocations) {
  const long before = standoff::test::allocationCount();
  auto* p = new int(3);
  EXPECT_GE(standoff::test::allocationCount() - before, 1);
  delete p;
}

}  // namespace
}  // namespace standoff::tracking
