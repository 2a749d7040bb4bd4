// The EKF behind the TargetTracker seam: partner tracks brought to now, the fusion rule by the
// number of partners, and the Singer prediction.
#include "tracking/ekf_tracker.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tracking/radar.h"
#include "tracking/target_prediction.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {
namespace {

const Eigen::Vector2d kUav(500, 0), kTarget(0, 0);

// A tracker that has absorbed a few returns of a target at the origin.
EkfTracker trackingTracker() {
  EkfTracker tracker(EkfOptions{}, 2);
  Radar radar(RadarOptions{}, 3);
  for (int k = 0; k < 5; ++k)
    tracker.step(radar.sample(kTarget, kUav), kUav, radar.noiseCovariance());
  return tracker;
}

Track partnerTrack(double offset) {
  Track t;
  t.x << offset, 1, 0, -offset, 0.5, 0;
  t.P = TargetMatrix::Identity() * 40.0;
  return t;
}

// The partner's track moved on `age` periods with the EKF's own model.
Track aged(const EkfTracker& tracker, Track t, int age) {
  const TargetMatrix& F = tracker.ekf().transition();
  for (int k = 0; k < age; ++k) {
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + tracker.ekf().processNoise();
  }
  return t;
}

TEST(EkfTracker, KnowsNothingBeforeAReturnOrAPartner) {
  EkfTracker tracker(EkfOptions{}, 1);
  EXPECT_FALSE(tracker.step(std::nullopt, kUav, Eigen::Matrix2d::Identity()));
  EXPECT_FALSE(tracker.hasTrack());
  tracker.clearPartners();
  Track fused = partnerTrack(7);
  EXPECT_FALSE(tracker.fuse(fused));
  EXPECT_EQ(fused.x, partnerTrack(7).x);  // untouched
}

TEST(EkfTracker, WithoutALocalTrackTheFirstPartnersIsUsed) {
  EkfTracker tracker(EkfOptions{}, 2);
  tracker.clearPartners();
  tracker.addPartner(partnerTrack(3), 0);
  tracker.addPartner(partnerTrack(9), 0);
  Track fused;
  ASSERT_TRUE(tracker.fuse(fused));
  EXPECT_EQ(fused.x, partnerTrack(3).x);
}

TEST(EkfTracker, OnePartnerIsFusedAsTwoTracksAfterBeingBroughtToNow) {
  const EkfTracker tracker = [] {
    EkfTracker t = trackingTracker();
    t.clearPartners();
    t.addPartner(partnerTrack(4), 2);
    return t;
  }();
  ASSERT_TRUE(tracker.hasTrack());
  Track fused;
  ASSERT_TRUE(tracker.fuse(fused));
  const Track expected = fuseTwoTracks(tracker.localTrack(), aged(tracker, partnerTrack(4), 2));
  EXPECT_EQ(fused.x, expected.x);
  EXPECT_EQ(fused.P, expected.P);
  // Not the same as fusing the stale track: the age did matter.
  EXPECT_NE(fused.x, fuseTwoTracks(tracker.localTrack(), partnerTrack(4)).x);
}

TEST(EkfTracker, SeveralPartnersAreFusedByCovarianceIntersection) {
  EkfTracker tracker = trackingTracker();
  tracker.clearPartners();
  tracker.addPartner(partnerTrack(4), 0);
  tracker.addPartner(partnerTrack(-6), 1);
  Track fused;
  ASSERT_TRUE(tracker.fuse(fused));
  const Track expected =
      fuseTracks(tracker.localTrack(), {partnerTrack(4), aged(tracker, partnerTrack(-6), 1)});
  EXPECT_EQ(fused.x, expected.x);
  // clearPartners() starts the next step afresh: alone again, the local track.
  tracker.clearPartners();
  ASSERT_TRUE(tracker.fuse(fused));
  EXPECT_EQ(fused.x, tracker.localTrack().x);
}

TEST(EkfTracker, ReportsTheNisOfItsFiltersLastUpdate) {
  EkfTracker tracker(EkfOptions{}, 1);
  Radar radar(RadarOptions{}, 5);
  EXPECT_TRUE(std::isnan(tracker.lastNis()));
  tracker.step(radar.sample(kTarget, kUav), kUav, radar.noiseCovariance());
  EXPECT_TRUE(std::isnan(tracker.lastNis()));  // the first return starts the track: no innovation
  tracker.step(radar.sample(kTarget, kUav), kUav, radar.noiseCovariance());
  EXPECT_TRUE(std::isfinite(tracker.lastNis()));
  EXPECT_GE(tracker.lastNis(), 0.0);
  EXPECT_EQ(tracker.lastNis(), tracker.ekf().lastNis());
}

TEST(EkfTracker, PredictsWithTheSingerModel) {
  const EkfTracker tracker = trackingTracker();
  Eigen::Matrix2Xd got(2, 6), expected(2, 6);
  tracker.predictPositions(partnerTrack(2).x, got);
  predictTargetPositions(partnerTrack(2).x, tracker.ekf().transition(), expected);
  EXPECT_EQ(got, expected);
  EXPECT_NE(got.col(5), got.col(0));
}

}  // namespace
}  // namespace standoff::tracking
