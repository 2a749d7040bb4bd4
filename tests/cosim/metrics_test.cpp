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
