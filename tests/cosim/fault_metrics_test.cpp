#include "cosim/fault_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

UavSample onCircle(double radius, double theta_deg, bool lost = false, int team_size = 3) {
  UavSample s;
  const double th = theta_deg * M_PI / 180;
  s.position = Eigen::Vector2d(radius * std::cos(th), radius * std::sin(th));
  s.lost = lost;
  s.team_size = lost ? 0 : team_size;
  return s;
}

FaultOptions options() {
  FaultOptions o;
  o.uav = 1;
  o.warmup_s = 0;
  o.rd = 500;
  return o;
}

TEST(FaultMetrics, NoLossNoReport) {
  FaultAccumulator f(options());
  f.add(0, {0, 0}, {onCircle(500, 0), onCircle(500, 120), onCircle(500, 240)});
  EXPECT_FALSE(f.result());
}

TEST(FaultMetrics, WindowsSplitAtTheFirstStepWithoutTheUav) {
  FaultAccumulator f(options());
  // Before: equally spaced at 510 m. After: the two survivors 120 deg apart at 480 m, so their
  // phase error w.r.t. pi is 60 deg.
  for (int k = 0; k < 4; ++k)
    f.add(0.5 * k, {0, 0}, {onCircle(510, 0), onCircle(510, 120), onCircle(510, 240)});
  for (int k = 4; k < 10; ++k)
    f.add(0.5 * k, {0, 0}, {onCircle(480, 0), onCircle(480, 120, true), onCircle(480, 240)});
  const auto r = f.result();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->uav, 1);
  EXPECT_DOUBLE_EQ(r->at_s, 2.0);
  EXPECT_EQ(r->survivors, 2);
  EXPECT_EQ(r->before.steps, 4);
  EXPECT_EQ(r->after.steps, 6);
  EXPECT_NEAR(r->before.mean_standoff_error_m.value(), 10, 1e-9);
  EXPECT_NEAR(*r->before.mean_phase_error_deg, 0, 1e-9);
  EXPECT_NEAR(r->after.mean_standoff_error_m.value(), 20, 1e-9);
  EXPECT_NEAR(*r->after.mean_phase_error_deg, 60, 1e-9);
  EXPECT_FALSE(r->respace_time_s);  // never within 10 deg
}

TEST(FaultMetrics, RespaceTimeIsTheStartOfTheFirstTenSecondsWithinTolerance) {
  FaultAccumulator f(options());
  f.add(0, {0, 0}, {onCircle(500, 0), onCircle(500, 120), onCircle(500, 240)});
  // Lost at t = 0.5; the survivors' gap opens 2 deg per step from 120 to 180, with a 2 s
  // excursion back out of tolerance in between (so the first entry does not hold for 10 s).
  double gap = 120;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.5 * k;
    gap = std::min(180.0, gap + 2);
    const double shown = t >= 18 && t < 20 ? 160 : gap;
    f.add(t, {0, 0}, {onCircle(500, 0), onCircle(500, 120, true), onCircle(500, shown)});
  }
  // Within 10 deg from gap 170 (k = 25, t = 12.5), out again at t = 18 .. 19.5, back at 20.
  const auto r = f.result();
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->respace_time_s);
  EXPECT_DOUBLE_EQ(*r->respace_time_s, 20 - 0.5);
}

TEST(FaultMetrics, DetectionWaitsForEverySurvivorToDropTheUav) {
  FaultAccumulator f(options());
  f.add(0, {0, 0}, {onCircle(500, 0), onCircle(500, 120), onCircle(500, 240)});
  f.add(0.5, {0, 0}, {onCircle(500, 0), onCircle(500, 120, true), onCircle(500, 240)});
  f.add(1.0, {0, 0}, {onCircle(500, 0, false, 2), onCircle(500, 120, true), onCircle(500, 240)});
  f.add(1.5, {0, 0},
        {onCircle(500, 0, false, 2), onCircle(500, 120, true), onCircle(500, 240, false, 2)});
  const auto r = f.result();
  ASSERT_TRUE(r && r->detected_s);
  EXPECT_DOUBLE_EQ(*r->detected_s, 1.0);
}

TEST(FaultMetrics, WarmupStepsCountInNeitherWindow) {
  FaultOptions o = options();
  o.warmup_s = 10;
  FaultAccumulator f(o);
  f.add(0, {0, 0}, {onCircle(500, 0), onCircle(500, 120), onCircle(500, 240)});
  f.add(5, {0, 0}, {onCircle(500, 0), onCircle(500, 120, true), onCircle(500, 240)});
  f.add(10, {0, 0}, {onCircle(500, 0), onCircle(500, 120, true), onCircle(500, 180)});
  const auto r = f.result();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->before.steps, 0);
  EXPECT_FALSE(r->before.mean_phase_error_deg);
  EXPECT_EQ(r->after.steps, 1);
}

}  // namespace
}  // namespace standoff::cosim
