// The road tracker against the Singer EKF on the same radar returns, on synthetic roads: the
// on-road error must be clearly lower, the off-road error bounded, and the 8 s prediction
// through a turn better.
#include "tracking/road_tracker.h"
#include "tracking/road_signals.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracking/ekf_tracker.h"
#include "tracking/radar.h"
#include "tracking/road_drive_comparison.h"
#include "tracking/target_prediction.h"

namespace standoff::tracking {
namespace {

using test::compareOnDrive;
using test::DriveComparison;
using test::PathDrive;
using test::PathSection;

constexpr int kRuns = 6;

void report(const DriveComparison& c) {
  ::testing::Test::RecordProperty("road_fused_rmse_m", std::to_string(c.road.fused.rmse()));
  ::testing::Test::RecordProperty("singer_fused_rmse_m", std::to_string(c.singer.fused.rmse()));
  ::testing::Test::RecordProperty("road_local_rmse_m", std::to_string(c.road.local.rmse()));
  ::testing::Test::RecordProperty("singer_local_rmse_m", std::to_string(c.singer.local.rmse()));
  ::testing::Test::RecordProperty("road_prediction8_rmse_m",
                                  std::to_string(c.road.predicted.rmse()));
  ::testing::Test::RecordProperty("singer_prediction8_rmse_m",
                                  std::to_string(c.singer.predicted.rmse()));
  std::printf(
      "    fused %.2f vs %.2f m, local %.2f vs %.2f m, 8 s prediction %.2f vs %.2f m, "
      "off-road %.2f vs %.2f m (road vs singer)\n",
      c.road.fused.rmse(), c.singer.fused.rmse(), c.road.local.rmse(), c.singer.local.rmse(),
      c.road.predicted.rmse(), c.singer.predicted.rmse(), c.road.off_road.rmse(),
      c.singer.off_road.rmse());
}

void expectClearlyBetterOnRoad(const DriveComparison& c) {
  report(c);
  ASSERT_GT(c.road.fused.n, 100);
  // The road removes the error across the lane. Along it both filters are limited by the same
  // radars, so the fused track (two UAVs 90 degrees apart, whose range errors are small along
  // any direction) gains less than the local one, whose cross-range error it removes.
  EXPECT_LT(c.road.fused.rmse(), 0.8 * c.singer.fused.rmse());
  EXPECT_LT(c.road.local.rmse(), 0.7 * c.singer.local.rmse());
}

TEST(RoadTracker, StraightRoadErrorIsClearlyBelowSinger) {
  auto map = test::straightMap();
  PathDrive drive({{test::lanePoints(*map, {"east"})}},
                  [](double t, double) { return 12.0 + 2.0 * std::sin(0.05 * t); });
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 400, kRuns));
}

TEST(RoadTracker, CurvedRoadErrorIsClearlyBelowSinger) {
  auto map = test::ringMap();
  auto loop = test::lanePoints(*map, {"ccw"});
  auto twice = loop;
  twice.insert(twice.end(), loop.begin() + 1, loop.end());
  PathDrive drive({{twice}}, [](double, double) { return 11.0; });
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 300, kRuns));
}

// Approach at 13 m/s, brake for the left turn, accelerate out of it.
double turnSpeed(double, double d) {
  if (d < 560) return 13.0;
  if (d < 600) return 13.0 - 7.0 * (d - 560) / 40;
  if (d < 620) return 6.0;
  return std::min(13.0, 6.0 + 0.1 * (d - 620));
}

TEST(RoadTracker, JunctionWithATurnErrorIsClearlyBelowSinger) {
  auto map = test::junctionMap();
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, turnSpeed);
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 200, kRuns));
}

TEST(RoadTracker, PredictionEightSecondsAheadThroughATurnBeatsSinger) {
  auto map = test::junctionMap();
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, turnSpeed);
  const DriveComparison c = compareOnDrive(map, drive, 200, kRuns);
  report(c);
  // Before the junction both predict straight on (the car turns); through it and out of it the
  // road tracker follows the lanes where the Singer model overshoots.
  EXPECT_LT(c.road.predicted.rmse(), 0.9 * c.singer.predicted.rmse());
}

TEST(RoadTracker, PredictingFromEveryLikelyLaneBeatsTheLikeliestLaneThroughATurn) {
  // In the junction the filter holds the car on the turn and on straight on for a few returns:
  // a prediction from the likeliest of them alone goes the wrong way whenever that one is wrong.
  auto map = test::junctionMap();
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, turnSpeed);
  RoadTrackerOptions one, several;
  one.prediction_lanes = 1;
  several.prediction_lanes = 4;
  const DriveComparison by_one = compareOnDrive(map, drive, 200, kRuns, 1.0, one);
  const DriveComparison by_several = compareOnDrive(map, drive, 200, kRuns, 1.0, several);
  std::printf("    8 s prediction: %.2f m from the likeliest lane, %.2f m from four\n",
              by_one.road.predicted.rmse(), by_several.road.predicted.rmse());
  EXPECT_LT(by_several.road.predicted.rmse(), by_one.road.predicted.rmse());
  // The estimate itself is the same: only the prediction changed.
  EXPECT_DOUBLE_EQ(by_several.road.fused.rmse(), by_one.road.fused.rmse());
}

TEST(RoadTracker, UTurnErrorIsClearlyBelowSinger) {
  auto map = test::uTurnMap();
  PathDrive drive({{test::lanePoints(*map, {"out", ":u", "back"})}}, [](double, double d) {
    if (d < 560) return 12.0;
    if (d < 600) return 12.0 - 9.0 * (d - 560) / 40;
    if (d < 612) return 3.0;
    return std::min(12.0, 3.0 + 0.15 * (d - 612));
  });
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 200, kRuns));
}

TEST(RoadTracker, StopAndGoErrorIsClearlyBelowSinger) {
  auto map = test::straightMap();
  // 12 m/s, braking at 3 m/s^2 at t = 30 s, standing until t = 60 s, then 2 m/s^2 back to 12.
  PathDrive drive({{test::lanePoints(*map, {"east"})}}, [](double t, double) {
    if (t < 30) return 12.0;
    if (t < 34) return 12.0 - 3.0 * (t - 30);
    if (t < 60) return 0.0;
    return std::min(12.0, 2.0 * (t - 60));
  });
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 240, kRuns));
}

// 13 m/s, braking at 4.5 m/s^2 (SUMO's default) to stand at the light's line 600 m on until
// t = 80 s, then pulling away at 2.5 m/s^2 into the left turn and out of it.
double stopAtTheLineSpeed(double t, double d) {
  if (t < 80) return std::min(13.0, std::sqrt(2.0 * 4.5 * std::max(0.0, 600.0 - d)));
  return std::min(d < 625 ? 6.0 : 13.0, 2.5 * (t - 80));
}

TEST(RoadTracker, ACarStoppingAtALightAndPullingAwayIsTrackedOnTheRoad) {
  auto map = test::junctionWithLightMap();
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, stopAtTheLineSpeed);
  const DriveComparison c = compareOnDrive(map, drive, 240, kRuns);
  expectClearlyBetterOnRoad(c);
  // The hypothesis held at the line and the pull-away prior are what keep the track there: a
  // filter lagging the braking carries the car over the line into the junction's lanes, from
  // which no hypothesis comes back, and one whose manoeuvre model starts at a = 0 falls behind
  // the car leaving the light.
  RoadTrackerOptions plain;
  plain.p_stop_at_line = 0;
  plain.pull_away_mean_mps2 = 0;
  plain.pull_away_sigma_mps2 = 0;
  plain.free_flow.p_to_free =
      0;  // the free-flow model would find the pull-away's acceleration itself
  plain.free_flow.pull_away_share = 0;
  const DriveComparison without = compareOnDrive(map, drive, 240, kRuns, 1.0, plain);
  std::printf("    without the stop line and the pull-away prior: fused %.2f m\n",
              without.road.fused.rmse());
  EXPECT_LT(c.road.fused.rmse(), 0.9 * without.road.fused.rmse());
}

TEST(RoadTracker, KnowingTheLightTheTrackAndItsPredictionFollowThePullAway) {
  // The light of stopAtTheLineSpeed: red until t = 80 s, green for 40 s.
  auto map = test::junctionWithLightMap();
  auto signals = std::make_shared<RoadSignals>(map->laneCount());
  const int program = signals->addProgram({"j", {{80, "rrr"}, {40, "GGG"}}, 0, 80});
  const int in = map->findLane("in");
  for (int i = 0; i < 3; ++i) signals->control(*map, in, map->lane(in).successors[i], program, i);
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, stopAtTheLineSpeed);
  // From the likeliest lane alone, which isolates what the light adds to the prediction; the
  // mixture over lanes (the default) takes part of the same error away without the light.
  RoadTrackerOptions one_lane;
  one_lane.prediction_lanes = 1;
  const DriveComparison lit = compareOnDrive(map, drive, 240, kRuns, 1.0, one_lane, signals);
  const DriveComparison dark = compareOnDrive(map, drive, 240, kRuns, 1.0, one_lane);
  const DriveComparison lit_mixed = compareOnDrive(map, drive, 240, kRuns, 1.0, {}, signals);
  const DriveComparison dark_mixed = compareOnDrive(map, drive, 240, kRuns);
  std::printf(
      "    with the light: fused %.2f m, 8 s prediction %.2f m (%.2f m from four lanes); "
      "without: %.2f / %.2f m (%.2f m)\n",
      lit.road.fused.rmse(), lit.road.predicted.rmse(), lit_mixed.road.predicted.rmse(),
      dark.road.fused.rmse(), dark.road.predicted.rmse(), dark_mixed.road.predicted.rmse());
  // The stopped model hands over at green instead of seconds later, and the prediction holds
  // the car at the line until green and pulls it away then (measured 3.01 / 26.4 m against
  // 3.28 / 29.2 m; from four lanes 24.7 against 25.9 m; the unknown turn is most of what is left
  // of the prediction's error).
  EXPECT_LT(lit.road.fused.rmse(), 0.95 * dark.road.fused.rmse());
  EXPECT_LT(lit.road.predicted.rmse(), 0.95 * dark.road.predicted.rmse());
  EXPECT_LT(lit_mixed.road.predicted.rmse(), dark_mixed.road.predicted.rmse());
}

TEST(RoadTracker, PullingAwayFromAQueueTheTrackKeepsUpWithTheCar) {
  auto map = test::straightMap();
  // Stop-and-go: standing at t = 30-60 s and 90-120 s, pulling away at 2.5 m/s^2.
  PathDrive drive({{test::lanePoints(*map, {"east"})}}, [](double t, double) {
    const double cycle = std::fmod(t, 60.0);
    if (cycle < 30) return std::min(12.0, 2.5 * cycle);
    if (cycle < 32.7) return std::max(0.0, 12.0 - 4.5 * (cycle - 30));
    return 0.0;
  });
  const DriveComparison c = compareOnDrive(map, drive, 480, kRuns);
  RoadTrackerOptions no_prior;
  no_prior.pull_away_mean_mps2 = 0;
  no_prior.pull_away_sigma_mps2 = 0;
  const DriveComparison without = compareOnDrive(map, drive, 480, kRuns, 1.0, no_prior);
  report(c);
  std::printf("    without the pull-away prior: fused %.2f m\n", without.road.fused.rmse());
  EXPECT_LT(c.road.fused.rmse(), without.road.fused.rmse());
  EXPECT_LT(c.road.fused.rmse(), 0.8 * c.singer.fused.rmse());
}

TEST(RoadTracker, SpeedingUpAfterATurnTheFreeFlowModelKeepsUpWithTheCar) {
  auto map = test::straightMap();  // limit 13.89 m/s
  // Every 40 s: brake at 3 m/s^2 to 5 m/s (a turn), hold it 3 s, speed up at 2.5 m/s^2 (SUMO's
  // cars: 2.6 less dawdling) back to the limit.
  PathDrive drive({{test::lanePoints(*map, {"east"})}}, [](double t, double) {
    const double cycle = std::fmod(t, 40.0);
    const double braked = 15 + (13.89 - 5) / 3, held = braked + 3;
    if (cycle < 15) return 13.89;
    if (cycle < braked) return 13.89 - 3 * (cycle - 15);
    if (cycle < held) return 5.0;
    return std::min(13.89, 5 + 2.5 * (cycle - held));
  });
  const DriveComparison c = compareOnDrive(map, drive, 240, kRuns);
  RoadTrackerOptions no_free_flow;
  no_free_flow.free_flow.p_to_free = 0;
  no_free_flow.free_flow.pull_away_share = 0;
  const DriveComparison without = compareOnDrive(map, drive, 240, kRuns, 1.0, no_free_flow);
  std::printf("    fused %.2f m, 8 s prediction %.2f m; without free flow: %.2f / %.2f m\n",
              c.road.fused.rmse(), c.road.predicted.rmse(), without.road.fused.rmse(),
              without.road.predicted.rmse());
  EXPECT_LT(c.road.fused.rmse(), 0.95 * without.road.fused.rmse());
  EXPECT_LT(c.road.predicted.rmse(), 0.95 * without.road.predicted.rmse());
}

// A slow driver (SUMO's speedFactor 0.8): cruising at 0.8 x the limit, slowing for a turn every
// 40 s and speeding back up to his own cruising speed, not to the limit.
double slowDriverSpeed(double t, double) {
  const double cruise = 0.8 * 13.89;
  const double cycle = std::fmod(t, 40.0);
  const double braked = 15 + (cruise - 4) / 3, held = braked + 3;
  if (cycle < 15) return cruise;
  if (cycle < braked) return cruise - 3 * (cycle - 15);
  if (cycle < held) return 4.0;
  return std::min(cruise, 4 + 2.5 * (cycle - held));
}

TEST(RoadTracker, LearnsTheSpeedFactorOfACarCruisingBelowTheLimit) {
  auto map = test::straightMap();  // limit 13.89 m/s
  PathDrive drive({{test::lanePoints(*map, {"east"})}}, slowDriverSpeed);
  RoadTrackerOptions options;
  options.learn_speed_factor = true;
  drive.sample(options.off_road.Ts, 400, 0.5);
  Radar radar(test::paperRadar(0), 7);
  RoadTrackerOptions fixed_options;
  fixed_options.learn_speed_factor = false;
  RoadTracker learning(map, options, 1);
  RoadTracker fixed(map, fixed_options, 1);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d uav = test::orbitingUavs(drive.truth[k], 0.3, 0.5, k).first;
    const auto z = radar.sample(drive.truth[k], uav);
    learning.step(z, uav, radar.noiseCovariance());
    fixed.step(z, uav, radar.noiseCovariance());
  }
  std::printf("    learnt speed factor %.3f (true 0.8)\n", learning.speedFactor());
  EXPECT_NEAR(learning.speedFactor(), 0.8, 0.05);
  EXPECT_EQ(fixed.speedFactor(), 1.0);
}

TEST(RoadTracker, WithItsSpeedFactorLearntASlowDriverIsPredictedBetter) {
  auto map = test::straightMap();
  PathDrive drive({{test::lanePoints(*map, {"east"})}}, slowDriverSpeed);
  RoadTrackerOptions learning, fixed_factor;
  learning.learn_speed_factor = true;
  fixed_factor.learn_speed_factor = false;
  const DriveComparison learnt = compareOnDrive(map, drive, 480, kRuns, 1.0, learning);
  const DriveComparison fixed = compareOnDrive(map, drive, 480, kRuns, 1.0, fixed_factor);
  std::printf("    fused %.2f m, 8 s prediction %.2f m; speed factor 1: %.2f / %.2f m\n",
              learnt.road.fused.rmse(), learnt.road.predicted.rmse(), fixed.road.fused.rmse(),
              fixed.road.predicted.rmse());
  // Speeding up, the free-flow model and the prediction aim at 11.1 m/s instead of 13.9.
  EXPECT_LT(learnt.road.predicted.rmse(), 0.9 * fixed.road.predicted.rmse());
  EXPECT_LT(learnt.road.fused.rmse(), fixed.road.fused.rmse());
}

TEST(RoadTracker, CarLeavingTheMapStaysBoundedAndIsTrackedOnTheRoadAgain) {
  auto map = test::straightMap();
  // On the road to x = 400, through a car park north of the road and back onto it at x = 520.
  PathDrive drive({{{{0, 0}, {400, 0}}, true},
                   {{{400, 0}, {420, 40}, {420, 160}, {500, 160}, {500, 40}, {520, 0}}, false},
                   {{{520, 0}, {4000, 0}}, true}},
                  [](double, double d) { return d > 400 && d < 770 ? 5.0 : 12.0; });
  const DriveComparison c = compareOnDrive(map, drive, 360, kRuns);
  report(c);
  ASSERT_GT(c.road.off_road.n, 50);
  // Off the map the road tracker becomes the Singer EKF once its off-road mode wins, which
  // takes a few steps after the car leaves the lane: bounded, and not much worse.
  EXPECT_LT(c.road.off_road.rmse(), 1.5 * c.singer.off_road.rmse());
  EXPECT_LT(c.max_off_road_error_road, 60.0);
  // Back on the road it snaps to it again.
  EXPECT_LT(c.road.fused.rmse(), 0.8 * c.singer.fused.rmse());
}

TEST(RoadTracker, PastADeadEndThePredictionFollowsTheCar) {
  // A map error: the lane ends at x = 300, the car drives on to x = 1500.
  auto map = test::buildMap({test::makeLane("short", {{0, 0}, {300, 0}})}, {});
  PathDrive drive({{{{0, 0}, {300, 0}, {1500, 0}}}}, [](double, double) { return 12.0; });
  const DriveComparison c = compareOnDrive(map, drive, 200, kRuns);
  report(c);
  EXPECT_LT(c.road.predicted.rmse(), 1.2 * c.singer.predicted.rmse());
  EXPECT_LT(c.road.fused.rmse(), 1.2 * c.singer.fused.rmse());
}

TEST(RoadTracker, WithoutRoadPredictionItPredictsBySingerFromItsRoadEstimate) {
  // 11 m/s counter-clockwise round a ring of radius 150 m.
  auto map = test::ringMap();
  RoadTrackerOptions along, singer;
  singer.predict_along_road = false;
  RoadTracker a(map, along, 1), b(map, singer, 1);
  Radar radar(test::paperRadar(0), 7);
  for (int k = 0; k < 40; ++k) {
    const double phi = 11.0 * 0.5 * k / 150.0;
    const Eigen::Vector2d car = 150.0 * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    const Eigen::Vector2d uav = car + Eigen::Vector2d(0, 500);
    const auto z = radar.sample(car, uav);
    a.step(z, uav, radar.noiseCovariance());
    b.step(z, uav, radar.noiseCovariance());
  }
  // The estimate is the same; only the prediction differs.
  ASSERT_TRUE(a.localTrack().x.isApprox(b.localTrack().x));
  Eigen::Matrix2Xd along_road(2, 17), by_singer(2, 17), expected(2, 17);
  a.predictPositions(a.localTrack().x, along_road);
  b.predictPositions(b.localTrack().x, by_singer);
  predictTargetPositions(b.localTrack().x, Ekf(EkfOptions{}).transition(), expected);
  EXPECT_TRUE(by_singer.isApprox(expected));
  // 8 s ahead the road prediction is still on the ring; Singer's has left it.
  EXPECT_NEAR(along_road.col(16).norm(), 150.0, 5.0);
  EXPECT_GT(std::abs(by_singer.col(16).norm() - 150.0), 10.0);
}

TEST(RoadTracker, MissedReturnsKeepTheErrorBelowSinger) {
  auto map = test::junctionMap();
  PathDrive drive({{test::lanePoints(*map, {"in", ":j_l", "north"})}}, turnSpeed);
  expectClearlyBetterOnRoad(compareOnDrive(map, drive, 200, kRuns, 0.7));
}

TEST(RoadTracker, StartsFromTheFirstReturnAndSnapsToTheRoad) {
  auto map = test::straightMap();
  RoadTracker tracker(map, RoadTrackerOptions{}, 1);
  const Eigen::Matrix2d R = radarNoiseCovariance(RadarOptions{});
  EXPECT_FALSE(tracker.step(std::nullopt, {500, 500}, R));
  EXPECT_FALSE(tracker.hasTrack());
  EXPECT_TRUE(tracker.step(Measurement{500.0, -M_PI / 2}, {100, 500}, R));
  ASSERT_TRUE(tracker.hasTrack());
  EXPECT_FALSE(tracker.hypotheses().empty());
  EXPECT_GT(tracker.roadProbability(), 0.4);
  EXPECT_NEAR(positionOf(tracker.localTrack().x).y(), 1.6, 2.0);  // between the two lanes
}

TEST(RoadTracker, FarFromEveryLaneItIsTheSingerTrackerExactly) {
  // One lane 10 km away: no candidate ever, so the off-road EKF is all there is.
  auto map = test::buildMap({test::makeLane("far", {{10000, 10000}, {10100, 10000}})}, {});
  RoadTracker road(map, RoadTrackerOptions{}, 1);
  EkfTracker singer(EkfOptions{}, 1);
  Radar radar(RadarOptions{}, 5);
  Eigen::Matrix2Xd road_positions(2, 17), singer_positions(2, 17);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d target(8.0 * 0.5 * k, 0.0), uav(target.x(), 500.0);
    const auto z = radar.sample(target, uav);
    road.step(z, uav, radar.noiseCovariance());
    singer.step(z, uav, radar.noiseCovariance());
  }
  EXPECT_TRUE(road.hypotheses().empty());
  EXPECT_EQ(road.roadProbability(), 0.0);
  EXPECT_TRUE(road.localTrack().x.isApprox(singer.localTrack().x, 1e-12));
  EXPECT_TRUE(road.localTrack().P.isApprox(singer.localTrack().P, 1e-12));
  road.predictPositions(road.localTrack().x, road_positions);
  singer.predictPositions(singer.localTrack().x, singer_positions);
  EXPECT_TRUE(road_positions.isApprox(singer_positions, 1e-12));
}

TEST(RoadTracker, OptionsAndMapAreValidated) {
  RoadTrackerOptions bad;
  bad.max_hypotheses = 0;
  EXPECT_NE(bad.validate().find("max_hypotheses"), std::string::npos);
  EXPECT_THROW(RoadTracker(test::straightMap(), bad, 1), std::invalid_argument);
  EXPECT_THROW(RoadTracker(nullptr, RoadTrackerOptions{}, 1), std::invalid_argument);
  RoadTrackerOptions p;
  p.p_move_to_stop = 1.5;
  EXPECT_NE(p.validate().find("p_move_to_stop"), std::string::npos);
}

}  // namespace
}  // namespace standoff::tracking
