#include "cosim/metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

UavSample at(double x, double y, double uv = 40, double uw = 0) {
  UavSample s;
  s.position = Eigen::Vector2d(x, y);
  s.command = s.flown = Eigen::Vector2d(uv, uw);
  s.fused_estimate = s.own_estimate = Eigen::Vector2d(0, 0);
  s.has_estimate = true;
  return s;
}

TEST(Metrics, PerfectAntipodalOrbitHasZeroErrors) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k < 10; ++k) {
    const double th = 0.1 * k;
    m.add(
        0.5 * k, {0, 0},
        {at(500 * std::cos(th), 500 * std::sin(th)), at(-500 * std::cos(th), -500 * std::sin(th))});
  }
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.mean_standoff_error_m.value(), 0, 1e-9);
  EXPECT_NEAR(r.mean_phase_error_deg.value(), 0, 1e-9);
  EXPECT_NEAR(r.min_separation_m.value(), 1000, 1e-9);
  EXPECT_EQ(r.steps, 10);
}

TEST(Metrics, StandoffAndPhaseErrorsFollowTheContract) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  // UAV 1 at 510 m (error 10), UAV 2 at 480 m (error 20), 90 degrees apart (phase error 90).
  m.add(0, {0, 0}, {at(510, 0), at(0, 480)});
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.mean_standoff_error_m.value(), 15, 1e-9);
  EXPECT_NEAR(r.rms_standoff_error_m.value(), std::sqrt((100 + 400) / 2.0), 1e-9);
  EXPECT_NEAR(r.mean_phase_error_deg.value(), 90, 1e-9);
}

TEST(Metrics, PerUavFiguresAreEachUavsOwnAndAverageToThePooledOnes) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k < 4; ++k) m.add(0.5 * k, {0, 0}, {at(510, 0, 45, 0.1), at(0, 480, 40, -0.1)});
  const LawMetrics r = m.result();
  ASSERT_EQ(r.per_uav.size(), 2u);
  EXPECT_NEAR(r.per_uav[0].mean_standoff_error_m.value(), 10, 1e-9);
  EXPECT_NEAR(r.per_uav[1].mean_standoff_error_m.value(), 20, 1e-9);
  EXPECT_NEAR(r.per_uav[0].uv_consumption.value(), 5 * 0.5 * 4, 1e-9);
  EXPECT_NEAR(r.per_uav[1].uv_consumption.value(), 0, 1e-9);
  EXPECT_NEAR(r.per_uav[1].uw_consumption.value(), 0.1 * 0.5 * 4, 1e-9);
  EXPECT_EQ(r.per_uav[0].steps, 4);
  EXPECT_NEAR(
      (r.per_uav[0].mean_standoff_error_m.value() + r.per_uav[1].mean_standoff_error_m.value()) / 2,
      r.mean_standoff_error_m.value(), 1e-9);
}

TEST(Metrics, WarmupStepsAreIgnoredButSeparationCountsThroughout) {
  MetricsAccumulator m(2, MetricsOptions{10, 0.5, 500, 40, 10, 0.2});
  m.add(0, {0, 0}, {at(100, 0), at(105, 0)});  // close pass during warm-up
  m.add(10, {0, 0}, {at(500, 0), at(-500, 0)});
  const LawMetrics r = m.result();
  EXPECT_EQ(r.steps, 1);
  EXPECT_NEAR(r.mean_standoff_error_m.value(), 0, 1e-9);
  EXPECT_NEAR(r.min_separation_m.value(), 5, 1e-9);
}

TEST(Metrics, ConsumptionIntegratesAndAveragesOverUavs) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k < 4; ++k) m.add(0.5 * k, {0, 0}, {at(500, 0, 45, 0.1), at(-500, 0, 40, -0.1)});
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.uv_consumption.value(), (5 * 0.5 * 4 + 0) / 2.0, 1e-9);
  EXPECT_NEAR(r.uw_consumption.value(), 0.1 * 0.5 * 4, 1e-9);
}

TEST(Metrics, LimitViolationsCountTheLawsOwnCommand) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  m.add(0, {0, 0}, {at(500, 0, 55, 0), at(-500, 0, 40, 0.1)});
  m.add(0.5, {0, 0}, {at(500, 0, 40, 0.3), at(-500, 0, 40, 0.2)});  // 0.2 is on the limit
  EXPECT_NEAR(m.result().limit_violation_frac.value(), 2.0 / 4.0, 1e-12);
}

TEST(Metrics, ThreeUavPhaseErrorUsesNeighbourGaps) {
  MetricsAccumulator m(3, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  auto polar = [](double deg) {
    return at(500 * std::cos(deg * M_PI / 180), 500 * std::sin(deg * M_PI / 180));
  };
  m.add(0, {0, 0}, {polar(0), polar(100), polar(240)});  // gaps 100, 140, 120
  EXPECT_NEAR(m.result().mean_phase_error_deg.value(), (20 + 20 + 0) / 3.0, 1e-9);
}

TEST(Metrics, SlotGapIsCounterClockwiseInZeroToTwoPi) {
  EXPECT_NEAR(slotGap({0, 0}, {1, 0}, {0, 1}), M_PI / 2, 1e-12);
  EXPECT_NEAR(slotGap({0, 0}, {0, 1}, {1, 0}), 3 * M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace standoff::cosim

namespace standoff::cosim {
namespace {

TEST(Metrics, FiguresWithNothingToComputeFromAreEmptyNotZero) {
  // A run shorter than the warm-up: no step counts, so no error, consumption or estimate figure.
  MetricsAccumulator m(2, MetricsOptions{60, 0.5, 500, 40, 10, 0.2});
  UavSample a, b;
  a.position = {500, 0};
  b.position = {-500, 0};
  m.add(0, {0, 0}, {a, b});
  const LawMetrics r = m.result();
  EXPECT_EQ(r.steps, 0);
  EXPECT_FALSE(r.mean_standoff_error_m);
  EXPECT_FALSE(r.rms_standoff_error_m);
  EXPECT_FALSE(r.mean_phase_error_deg);
  EXPECT_FALSE(r.uv_consumption);
  EXPECT_FALSE(r.target_rmse_m);
  EXPECT_FALSE(r.target_rmse_single_m[0]);
  EXPECT_FALSE(r.limit_violation_frac);
  EXPECT_FALSE(r.solve_us_mean);
  EXPECT_FALSE(r.per_uav[1].mean_standoff_error_m);
  EXPECT_NEAR(r.min_separation_m.value(), 1000, 1e-9);  // separation counts from the first step
}

TEST(Metrics, NoMeasurementMeansNoTrackErrorAndOneSurvivorNoPhaseError) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  UavSample a, b;
  a.position = {510, 0};
  b.lost = true;
  m.add(0, {0, 0}, {a, b});
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.mean_standoff_error_m.value(), 10, 1e-9);
  EXPECT_FALSE(r.target_rmse_m);         // has_estimate was never set
  EXPECT_FALSE(r.mean_phase_error_deg);  // one UAV flying
  EXPECT_FALSE(r.min_separation_m);      // never two at once
  EXPECT_FALSE(r.per_uav[1].mean_standoff_error_m);
}

}  // namespace
}  // namespace standoff::cosim

namespace standoff::cosim {
namespace {

TEST(Metrics, NonConvergedFractionCountsTheSolvesThatDidNotConverge) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  UavSample a, b;
  a.position = {500, 0};
  b.position = {-500, 0};
  b.converged = false;
  m.add(0, {0, 0}, {a, b});
  a.converged = false;
  m.add(0.5, {0, 0}, {a, b});
  EXPECT_NEAR(m.result().nonconverged_frac.value(), 3.0 / 4.0, 1e-12);
}

}  // namespace
}  // namespace standoff::cosim

namespace standoff::cosim {
namespace {

// A car driving a straight line at constant velocity, and each UAV's fused track of it.
Eigen::Vector2d straightCarAt(double t) { return {10 * t, 5 * t}; }

// The fused track of a UAV at time t whose prediction h seconds ahead misses the car's true
// position at t + h by offsets[j] (in x) at horizon j.
FusedTrackSample predictionOf(double t, const std::array<double, kPredictionHorizons>& offsets) {
  FusedTrackSample track;
  for (int j = 0; j < kPredictionHorizons; ++j)
    track.predicted[j] =
        straightCarAt(t + kPredictionHorizonsS[j]) + Eigen::Vector2d(offsets[j], 0);
  return track;
}

// Two UAVs on the circle around the car, both with an estimate.
std::vector<UavSample> twoTrackingUavs(double t) {
  std::vector<UavSample> uavs = {at(500, 0), at(-500, 0)};
  for (UavSample& u : uavs) {
    u.position += straightCarAt(t);
    u.fused_estimate = u.own_estimate = straightCarAt(t);
  }
  return uavs;
}

TEST(Metrics, PredictionHorizonsAreWholeControlPeriodsOrNotScored) {
  using Steps = std::array<int, kPredictionHorizons>;
  EXPECT_EQ(predictionHorizonSteps(0.5), (Steps{4, 8, 16}));
  EXPECT_EQ(predictionColumns(0.5), 17);
  EXPECT_EQ(predictionHorizonSteps(1.6), (Steps{0, 0, 5}));  // 2 / 1.6 and 4 / 1.6 are not whole
  EXPECT_EQ(predictionHorizonSteps(0.3), (Steps{0, 0, 0}));
  EXPECT_EQ(predictionColumns(0.3), 1);
  EXPECT_EQ(predictionHorizonSteps(10), (Steps{0, 0, 0}));  // a horizon shorter than a period
}

TEST(Metrics, PerfectPredictionOfAConstantVelocityCarScoresZero) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    m.add(t, straightCarAt(t), twoTrackingUavs(t),
          {predictionOf(t, {0, 0, 0}), predictionOf(t, {0, 0, 0})});
  }
  const LawMetrics r = m.result();
  for (int j = 0; j < kPredictionHorizons; ++j)
    EXPECT_NEAR(r.prediction_rmse_m[j].value(), 0, 1e-9) << kPredictionHorizonsS[j];
}

TEST(Metrics, PredictionOffsetIsTheScoreOfEachHorizon) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    // UAV 0 misses by +1, +2, +3 m at 2, 4, 8 s; UAV 1 by -1, -2, -3: the pooled RMSE is the
    // offset.
    m.add(t, straightCarAt(t), twoTrackingUavs(t),
          {predictionOf(t, {1, 2, 3}), predictionOf(t, {-1, -2, -3})});
  }
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.prediction_rmse_m[0].value(), 1, 1e-9);
  EXPECT_NEAR(r.prediction_rmse_m[1].value(), 2, 1e-9);
  EXPECT_NEAR(r.prediction_rmse_m[2].value(), 3, 1e-9);
}

TEST(Metrics, PredictionWhoseTimeLiesAfterTheRunsEndContributesNothing) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  // Ten steps, t = 0 .. 4.5 s. The 2 s predictions made from t = 2.5 s on, and the 4 s ones
  // from t = 0.5 s on, would come due after the end: they miss by 1000 m and must not count.
  // No 8 s prediction can come due.
  for (int k = 0; k < 10; ++k) {
    const double t = 0.5 * k;
    const std::array<double, kPredictionHorizons> offsets = {t + 2 <= 4.5 ? 1.0 : 1000.0,
                                                             t + 4 <= 4.5 ? 2.0 : 1000.0, 1000.0};
    m.add(t, straightCarAt(t), twoTrackingUavs(t),
          {predictionOf(t, offsets), predictionOf(t, offsets)});
  }
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.prediction_rmse_m[0].value(), 1, 1e-9);
  EXPECT_NEAR(r.prediction_rmse_m[1].value(), 2, 1e-9);
  EXPECT_FALSE(r.prediction_rmse_m[2]);  // null, not 0
}

TEST(Metrics, OnlyPredictionsMadeAfterTheWarmupByAFlyingUavWithAnEstimateCount) {
  MetricsAccumulator m(2, MetricsOptions{5, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    std::vector<UavSample> uavs = twoTrackingUavs(t);
    // UAV 1 flies without an estimate until 10 s and is lost from 15 s: its predictions of
    // those steps (and every prediction of the warm-up) miss by 1000 m.
    uavs[1].has_estimate = t >= 10;
    uavs[1].lost = t >= 15;
    const bool counts1 = t >= 10 && t < 15;
    const double warm = t >= 5 ? 1 : 1000;
    m.add(t, straightCarAt(t), uavs,
          {predictionOf(t, {warm, warm, warm}),
           predictionOf(t, counts1 ? std::array<double, 3>{warm, warm, warm}
                                   : std::array<double, 3>{1000, 1000, 1000})});
  }
  const LawMetrics r = m.result();
  for (int j = 0; j < kPredictionHorizons; ++j)
    EXPECT_NEAR(r.prediction_rmse_m[j].value(), 1, 1e-9) << kPredictionHorizonsS[j];
}

TEST(Metrics, HorizonsThatTsDoesNotDivideAreNull) {
  MetricsAccumulator m(2, MetricsOptions{0, 1.6, 500, 40, 10, 0.2});
  for (int k = 0; k <= 20; ++k) {
    const double t = 1.6 * k;
    m.add(t, straightCarAt(t), twoTrackingUavs(t),
          {predictionOf(t, {1, 2, 3}), predictionOf(t, {1, 2, 3})});
  }
  const LawMetrics r = m.result();
  EXPECT_FALSE(r.prediction_rmse_m[0]);
  EXPECT_FALSE(r.prediction_rmse_m[1]);
  EXPECT_NEAR(r.prediction_rmse_m[2].value(), 3, 1e-9);
}

TEST(Metrics, TargetNeesIsTheMeanPositionNeesOfTheFusedTrack) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  std::vector<UavSample> uavs = twoTrackingUavs(0);
  std::vector<FusedTrackSample> tracks(2);
  // UAV 0: error (3, 4) with P = diag(4, 16): 9/4 + 16/16 = 3.25.
  uavs[0].fused_estimate = Eigen::Vector2d(3, 4);
  tracks[0].position_cov << 4, 0, 0, 16;
  // UAV 1: error (1, 0) with P = [2 1; 1 2], P^-1 = [2 -1; -1 2] / 3: 2/3.
  uavs[1].fused_estimate = Eigen::Vector2d(1, 0);
  tracks[1].position_cov << 2, 1, 1, 2;
  m.add(0, {0, 0}, uavs, tracks);
  EXPECT_NEAR(m.result().target_nees.value(), (3.25 + 2.0 / 3.0) / 2, 1e-12);
}

TEST(Metrics, TargetNeesSkipsTheWarmupLostUavsAndUavsWithoutAnEstimate) {
  MetricsAccumulator m(3, MetricsOptions{1, 0.5, 500, 40, 10, 0.2});
  std::vector<UavSample> uavs = {at(500, 0), at(-500, 0), at(0, 500)};
  std::vector<FusedTrackSample> tracks(3);
  for (UavSample& u : uavs) u.fused_estimate = Eigen::Vector2d(2, 0);  // NEES 4 with P = I
  m.add(0, {0, 0}, uavs, tracks);                                      // warm-up
  uavs[1].lost = true;
  uavs[2].has_estimate = false;
  uavs[0].fused_estimate = Eigen::Vector2d(1, 0);  // NEES 1
  m.add(1, {0, 0}, uavs, tracks);
  EXPECT_NEAR(m.result().target_nees.value(), 1, 1e-12);
}

TEST(Metrics, TrackFiguresWithoutAStepAfterTheWarmupOrWithoutTracksAreNull) {
  MetricsAccumulator warm(2, MetricsOptions{60, 0.5, 500, 40, 10, 0.2});
  MetricsAccumulator untracked(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.5 * k;
    warm.add(t, straightCarAt(t), twoTrackingUavs(t),
             {predictionOf(t, {1, 2, 3}), predictionOf(t, {1, 2, 3})});
    untracked.add(t, straightCarAt(t), twoTrackingUavs(t));
  }
  for (const LawMetrics& r : {warm.result(), untracked.result()}) {
    for (const Metric& p : r.prediction_rmse_m) EXPECT_FALSE(p);
    EXPECT_FALSE(r.target_nees);
  }
  EXPECT_FALSE(warm.result().max_standoff_error_m);
  EXPECT_FALSE(warm.result().p99_standoff_error_m);
  EXPECT_TRUE(untracked.result().max_standoff_error_m);  // only the track figures need tracks
}

TEST(Metrics, MaxAndP99StandoffErrorOfAKnownSeries) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  // Pooled errors 1 .. 200 m (UAV 0: 1 .. 100, UAV 1: 101 .. 200), then a step with UAV 0 on
  // the circle (error 0) and UAV 1 lost far away (not counted).
  for (int k = 1; k <= 100; ++k) m.add(0.5 * k, {0, 0}, {at(500 + k, 0), at(-(600 + k), 0)});
  UavSample lost = at(0, 5000);
  lost.lost = true;
  m.add(51, {0, 0}, {at(500, 0), lost});
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.max_standoff_error_m.value(), 200, 1e-9);
  // Nearest rank: the ceil(0.99 * 201)-th = 199th smallest of {0, 1, ..., 200} is 198.
  EXPECT_NEAR(r.p99_standoff_error_m.value(), 198, 1e-9);
}

TEST(Metrics, P99OfFewSamplesIsTheirMax) {
  MetricsAccumulator m(2, MetricsOptions{0, 0.5, 500, 40, 10, 0.2});
  m.add(0, {0, 0}, {at(510, 0), at(-520, 0)});
  m.add(0.5, {0, 0}, {at(505, 0), at(-500, 0)});
  const LawMetrics r = m.result();
  EXPECT_NEAR(r.max_standoff_error_m.value(), 20, 1e-9);
  EXPECT_NEAR(r.p99_standoff_error_m.value(), 20, 1e-9);
}

TEST(Metrics, MeasuredFractionIsTheShareOfLooksThatReturnedTheCar) {
  MetricsAccumulator m(2, MetricsOptions{1.0, 0.5, 500, 40, 10, 0.2});
  UavSample a, b;
  a.position = {500, 0};
  b.position = {-500, 0};
  a.measured = b.measured = true;
  m.add(0, {0, 0}, {a, b});                // warm-up: not counted
  EXPECT_FALSE(m.result().measured_frac);  // no look after the warm-up yet: null, not 0
  a.measured = false;
  m.add(1.0, {0, 0}, {a, b});
  b.lost = true;  // a lost UAV looks no more
  m.add(1.5, {0, 0}, {a, b});
  a.measured = true;
  m.add(2.0, {0, 0}, {a, b});
  EXPECT_NEAR(m.result().measured_frac.value(), 2.0 / 4.0, 1e-12);
}

}  // namespace
}  // namespace standoff::cosim
