// predict() and update() must not touch the heap. This program replaces the global operator
// new to count allocations, so it is a separate executable from the other tracking tests.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "tracking/ekf.h"
#include "tracking/radar.h"
#include "tracking/track_fusion.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace standoff::tracking {
namespace {

TEST(EkfAllocation, PredictAndUpdateDoNotAllocate) {
  Ekf ekf(EkfOptions{});
  Radar radar(RadarOptions{}, 1);
  const Eigen::Vector2d uav(500, 0), target(0, 0);
  ekf.update(*radar.sample(target, uav), uav, radar.noiseCovariance());
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) {
    ekf.predict();
    ekf.update(*radar.sample(target, uav), uav, radar.noiseCovariance());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(EkfAllocation, TwoTrackFusionDoesNotAllocate) {
  const Track a{TargetVector::Ones(), TargetMatrix::Identity() * 2.0};
  const Track b{TargetVector::Zero(), TargetMatrix::Identity() * 3.0};
  const long before = g_allocations.load();
  const Track fused = fuseTwoTracks(a, b);
  const Track ci = covarianceIntersection(a, b);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_LT(fused.P.trace() + ci.P.trace(), 100.0);
}

TEST(EkfAllocation, CounterSeesHeapAllocations) {
  // Guards the test itself: if operator new were not replaced, the checks above would pass
  // vacuously.
  const long before = g_allocations.load();
  auto* p = new int(3);
  EXPECT_EQ(g_allocations.load() - before, 1);
  delete p;
}

}  // namespace
}  // namespace standoff::tracking
