// The along-road models of a road hypothesis: the free-flow model's mean step and its Jacobian,
// the models' switch matrix, and a stopped car's pull-away into the moving models.
#include "tracking/road_hypothesis.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tracking/singer_model.h"

namespace standoff::tracking {
namespace {

constexpr double kLimit = 13.89;

TEST(FreeFlowModel, ItsJacobianIsTheFiniteDifferenceOfItsStep) {
  const AlongModels models = makeAlongModels({});
  for (double v : {0.5, 4.0, 9.0, 13.0, 16.0, 25.0}) {
    const AlongVector x(10.0, v, 0.7);
    AlongMatrix J;
    freeFlowStep(models, x, kLimit, &J);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      AlongVector up = x, down = x;
      up(k) += h, down(k) -= h;
      const AlongVector column = (freeFlowStep(models, up, kLimit, nullptr) -
                                  freeFlowStep(models, down, kLimit, nullptr)) /
                                 (2 * h);
      EXPECT_TRUE(column.isApprox(J.col(k), 1e-6)) << "v = " << v << ", column " << k << ":\n"
                                                   << column << "\nvs\n"
                                                   << J.col(k);
    }
  }
}

TEST(FreeFlowModel, AtTheLimitItIsTheSingerModel) {
  const AlongModels models = makeAlongModels({});
  const AlongVector x(3.0, kLimit, 0.4);
  EXPECT_TRUE(freeFlowStep(models, x, kLimit, nullptr).isApprox(models.F[kFreeFlow] * x, 1e-12));
}

TEST(FreeFlowModel, ACarAtRestSpeedsUpAtTheFreeRoadAccelerationAndSettlesAtTheLimit) {
  AlongModelOptions options;
  const AlongModels models = makeAlongModels(options);
  AlongVector x(0, 0, 0);
  // The acceleration settles on a_max within a few 1 / alpha ...
  for (int k = 0; k < 4; ++k) x = freeFlowStep(models, x, kLimit, nullptr);
  EXPECT_NEAR(x(2), options.free_flow.accel_mps2, 0.3);
  // ... and the speed on the limit, without overshooting it by more than a few per cent.
  double fastest = 0;
  for (int k = 0; k < 120; ++k) {
    x = freeFlowStep(models, x, kLimit, nullptr);
    fastest = std::max(fastest, x(1));
  }
  EXPECT_NEAR(x(1), kLimit, 0.05);
  EXPECT_LT(fastest, 1.03 * kLimit);
}

TEST(AlongModels, EveryRowOfTheSwitchMatrixIsADistribution) {
  const AlongModels models = makeAlongModels({});
  for (int i = 0; i < kRoadModels; ++i) {
    EXPECT_NEAR(models.transition.row(i).sum(), 1.0, 1e-12) << i;
    EXPECT_GE(models.transition.row(i).minCoeff(), 0.0) << i;
  }
}

TEST(AlongModels, AStoppedCarPullsAwayIntoBothMovingModelsWithTheirAcceleration) {
  AlongModelOptions options;
  const AlongModels models = makeAlongModels(options);
  RoadHypothesis h;
  h.lane = 0;
  for (AlongEstimate& e : h.model) {
    e.x = AlongVector(50, 0, 0);
    e.P = AlongVector(4, 1e-4, 1e-4).asDiagonal();
  }
  h.probability[kStopped] = 1.0;
  predictHypothesis(models, h, kLimit, 1.0);  // a light just turned green: it starts now
  EXPECT_NEAR(h.probability[kStopped], 0.0, 1e-12);
  EXPECT_NEAR(h.probability[kFreeFlow], options.free_flow.pull_away_share, 1e-12);
  EXPECT_NEAR(h.probability[kManoeuvre], 1.0 - options.free_flow.pull_away_share, 1e-12);
  // Both start from the pull-away prior; the free driver's acceleration heads for a_max.
  EXPECT_GT(h.model[kManoeuvre].x(1), 0.0);
  EXPECT_GT(h.model[kFreeFlow].x(2), h.model[kManoeuvre].x(2));
}

}  // namespace
}  // namespace standoff::tracking
