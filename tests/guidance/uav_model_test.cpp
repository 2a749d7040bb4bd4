// The UAV truth model and the prediction models.
#include "guidance/uav_model.h"

#include <cmath>

#include <gtest/gtest.h>

#include "guidance/prediction_model.h"

namespace standoff::guidance {
namespace {

TEST(UavModelTest, TruthLagApproachesTheCommandExponentially) {
  UavState x;
  x << 0, 0, 0, 30.0, 0.0;
  const UavState next = integrateTruth(x, Control(40.0, 0.1), 0.5, 50, UavDynamics{});
  // RK4 with 50 substeps: truncation error ~1e-8 m/s.
  EXPECT_NEAR(next(kV), 40.0 + (30.0 - 40.0) * std::exp(-1.5), 1e-6);
  EXPECT_NEAR(next(kOmega), 0.1 * (1.0 - std::exp(-1.5)), 1e-8);
}

TEST(UavModelTest, TruthFliesACircleAtConstantRate) {
  UavState x;
  x << 0, 0, 0, 40.0, 0.08;
  UavState s = x;
  for (int i = 0; i < 100; ++i) s = integrateTruth(s, Control(40.0, 0.08), 0.5, 10, UavDynamics{});
  // Centre at (0, 500): the radius stays rd = v / omega.
  EXPECT_NEAR(std::hypot(s(kX), s(kY) - 500.0), 500.0, 1e-6);
}

TEST(UavModelTest, ExactLagPredictionMatchesTheTruthLag) {
  NmpcOptions options;
  options.prediction = Prediction::ExactLag;
  const PredictionModel model = PredictionModel::fromOptions(options);
  UavState x;
  x << 0, 0, 0, 30.0, -0.1;
  const UavState p = model.step(x, Control(45.0, 0.2));
  const UavState t = integrateTruth(x, Control(45.0, 0.2), 0.5, 50, UavDynamics{});
  EXPECT_NEAR(p(kV), t(kV), 1e-6);  // RK4 truncation of the truth
  EXPECT_NEAR(p(kOmega), t(kOmega), 1e-8);
}

TEST(UavModelTest, EulerPredictionOvershootsTheLagAsEq4Says) {
  const PredictionModel model = PredictionModel::fromOptions(NmpcOptions::paperScenario());
  UavState x;
  x << 0, 0, 0, 30.0, 0.0;
  EXPECT_NEAR(model.step(x, Control(40.0, 0.0))(kV), 45.0, 1e-12);  // 30 + 1.5 * 10
}

TEST(UavModelTest, SaturateClampsIntoTheBox) {
  AircraftLimits limits;
  EXPECT_EQ(limits.saturate(Control(70.0, -0.5)), Control(50.0, -0.2));
  EXPECT_TRUE(limits.within(Control(30.0, 0.2)));
  EXPECT_FALSE(limits.within(Control(29.0, 0.0)));
  limits.hard = false;
  EXPECT_EQ(limits.applied(Control(70.0, -0.5)), Control(70.0, -0.5));
}

TEST(UavModelTest, PredictPositionsHoldsTheLastControl) {
  const PredictionModel model = PredictionModel::fromOptions(NmpcOptions{});
  UavState x;
  x << 0, 0, 0, 40.0, 0.0;
  ControlSequence u(2, 1);
  u << 40.0, 0.0;
  PositionSequence out;
  predictPositions(x, u, 4, model, out);
  ASSERT_EQ(out.cols(), 5);
  EXPECT_NEAR(out(0, 4), 80.0, 1e-12);
  EXPECT_NEAR(out(1, 4), 0.0, 1e-12);
}

}  // namespace
}  // namespace standoff::guidance
