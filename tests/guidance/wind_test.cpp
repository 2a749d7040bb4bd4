// The wind triangle: the aircraft fly through the air mass and the air mass drifts with the
// wind, in the truth, in the NMPC's prediction and in the meteorological convention of the keys.
#include "guidance/wind.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "guidance/nmpc_objective.h"
#include "guidance/nmpc_options.h"
#include "guidance/prediction_model.h"
#include "guidance/uav_model.h"
#include "guidance/wind_estimator.h"
#include "tests/guidance/random_problems.h"

namespace standoff::guidance {
namespace {

TEST(WindTest, SteadyWindPointsWhereTheAirGoes) {
  // A north wind blows towards the south (-y), an east wind towards the west (-x).
  EXPECT_NEAR(steadyWind(8.0, 0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(steadyWind(8.0, 0.0).y(), -8.0, 1e-12);
  EXPECT_NEAR(steadyWind(8.0, 90.0).x(), -8.0, 1e-12);
  EXPECT_NEAR(steadyWind(8.0, 90.0).y(), 0.0, 1e-12);
  EXPECT_NEAR(steadyWind(5.0, 225.0).x(), 5.0 / std::sqrt(2.0), 1e-12);  // from the south-west
  EXPECT_NEAR(steadyWind(5.0, 225.0).y(), 5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(steadyWind(0.0, 123.0), Eigen::Vector2d::Zero());
}

TEST(WindTest, GroundVelocityIsAirVelocityPlusWind) {
  UavState x;
  x << 0, 0, 0.3, 40.0, 0.0;
  const Eigen::Vector2d wind(3.0, -7.0);
  const Eigen::Vector2d ground = groundVelocity(x, wind);
  EXPECT_NEAR(ground.x(), 40.0 * std::cos(0.3) + 3.0, 1e-12);
  EXPECT_NEAR(ground.y(), 40.0 * std::sin(0.3) - 7.0, 1e-12);
  // The airspeed is the state's v whatever the wind; the ground speed is not.
  EXPECT_NEAR(airVelocity(x).norm(), 40.0, 1e-12);
  EXPECT_GT(std::abs(ground.norm() - 40.0), 1.0);
}

TEST(WindTest, StraightFlightCoversAirspeedAlongTheHeadingPlusTheWind) {
  UavState x;
  x << 10.0, -20.0, 1.1, 40.0, 0.0;
  const Eigen::Vector2d wind = steadyWind(12.0, 300.0);
  UavState s = x;
  for (int i = 0; i < 60; ++i) s = integrateTruth(s, Control(40.0, 0.0), 0.5, 4, {}, wind);
  const Eigen::Vector2d expected =
      x.head<2>() + 30.0 * (40.0 * Eigen::Vector2d(std::cos(1.1), std::sin(1.1)) + wind);
  EXPECT_NEAR((s.head<2>() - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s(kPsi), 1.1, 1e-12);  // the wind turns nothing: psi is the heading
}

TEST(WindTest, ACircleInTheAirDriftsWithTheWindOverTheGround) {
  // Constant airspeed and turn rate: a circle in the air mass, whose centre drifts with the
  // wind; after one turn the aircraft is back on its start's air track, moved by wind x period.
  UavState x;
  x << 0, 0, 0, 40.0, 0.08;
  const Eigen::Vector2d wind(6.0, 2.5);
  const int steps = 314;  // Ts = 0.25: 78.5 s, one turn of 2 pi / 0.08 = 78.54 s
  const double dt = (2.0 * M_PI / 0.08) / steps;
  UavState s = x, still = x;
  for (int i = 0; i < steps; ++i) {
    s = integrateTruth(s, Control(40.0, 0.08), dt, 10, {}, wind);
    still = integrateTruth(still, Control(40.0, 0.08), dt, 10, {});
  }
  EXPECT_NEAR(still.head<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR((s.head<2>() - wind * (2.0 * M_PI / 0.08)).norm(), 0.0, 1e-6);
}

TEST(WindTest, PredictionDriftsWithTheWindItIsGiven) {
  NmpcOptions options;
  PredictionModel model = PredictionModel::fromOptions(options);
  UavState x0;
  x0 << 100, 200, 0.7, 38.0, 0.05;
  ControlSequence controls = ControlSequence::Zero(2, options.horizon);
  controls.row(0).setConstant(42.0);
  controls.row(1).setConstant(0.1);
  PositionSequence still, windy;
  predictPositions(x0, controls, options.horizon, model, still);
  model.wind = Eigen::Vector2d(-4.0, 9.0);
  predictPositions(x0, controls, options.horizon, model, windy);
  for (int k = 0; k <= options.horizon; ++k) {
    const Eigen::Vector2d drift = (k * model.ts) * model.wind;
    EXPECT_NEAR((windy.col(k) - still.col(k) - drift).norm(), 0.0, 1e-9) << "k = " << k;
  }
}

// A circling aircraft's problem over the default horizon, in `wind` with `gust` decaying by
// `decay`, and its constant circling plan.
struct CirclingProblem {
  NmpcOptions options;
  NmpcProblem problem;
  ControlSequence controls;
};

CirclingProblem circling(const Eigen::Vector2d& wind, const Eigen::Vector2d& gust, double decay) {
  CirclingProblem c;
  c.problem.x0 << 0, 500, 0, 40.0, 0.08;
  c.problem.wind = wind;
  c.problem.gust = gust;
  c.problem.gust_decay = decay;
  c.problem.target_positions = PositionSequence::Zero(2, c.options.horizon + 1);
  c.controls = ControlSequence::Zero(2, c.options.horizon);
  c.controls.row(0).setConstant(40.0);
  c.controls.row(1).setConstant(0.08);
  return c;
}

TEST(WindTest, ObjectiveRolloutFliesTheProblemsWind) {
  const CirclingProblem c = circling(Eigen::Vector2d(7.0, -3.0), Eigen::Vector2d::Zero(), 0.0);
  NmpcObjective objective(c.options);
  objective.cost(c.problem, c.controls);
  PredictionModel windy = PredictionModel::fromOptions(c.options);
  windy.wind = c.problem.wind;
  PositionSequence expected;
  predictPositions(c.problem.x0, c.controls, c.options.horizon, windy, expected);
  for (int k = 0; k <= c.options.horizon; ++k) {
    EXPECT_NEAR((objective.trajectory().col(k).head<2>() - expected.col(k)).norm(), 0.0, 1e-9);
  }
}

TEST(WindTest, RolloutFliesTheGustOfNowDecayingTowardsTheMean) {
  const CirclingProblem c = circling(Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(-1.0, 2.0), 0.9);
  NmpcObjective objective(c.options);
  objective.cost(c.problem, c.controls);
  // Against still air: step k drifts by Ts (wind + 0.9^k gust).
  const CirclingProblem still = circling(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0);
  NmpcObjective reference(still.options);
  reference.cost(still.problem, still.controls);
  const WindKnowledge knowledge{c.problem.wind, c.problem.gust, c.problem.gust_decay};
  const double ts = PredictionModel::fromOptions(c.options).ts;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  for (int k = 0; k <= c.options.horizon; ++k) {
    const Eigen::Vector2d moved =
        objective.trajectory().col(k).head<2>() - reference.trajectory().col(k).head<2>();
    EXPECT_NEAR((moved - drift).norm(), 0.0, 1e-9) << "k = " << k;
    drift += ts * knowledge.ahead(k);
  }
  EXPECT_NEAR((knowledge.ahead(0) - knowledge.now()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((knowledge.ahead(200) - c.problem.wind).norm(), 0.0, 1e-8);
}

TEST(WindTest, PhaseReliefStartsAtHalfTheMarginAndStopsAtAFifth) {
  EXPECT_EQ(phaseReliefScale(0.0, 10.0), 1.0);
  EXPECT_EQ(phaseReliefScale(4.0, 10.0), 1.0);  // below half the margin: the options' weight
  EXPECT_EQ(phaseReliefScale(5.0, 10.0), 1.0);
  EXPECT_NEAR(phaseReliefScale(8.0, 10.0), 0.4, 1e-12);
  EXPECT_NEAR(phaseReliefScale(9.0, 10.0), 0.2, 1e-12);
  EXPECT_EQ(phaseReliefScale(12.0, 10.0), 0.2);
}

TEST(WindTest, PhaseWeightScaleMultipliesOnlyThePhaseTerms) {
  // J(scale) = J(without phase) + scale x (J(1) - J(without phase)), on random problems.
  NmpcOptions options;
  std::mt19937 rng(5);
  NmpcObjective objective(options);
  for (int i = 0; i < 20; ++i) {
    RandomProblem rp = makeRandomProblem(options, RandomProblemKind::PenaltiesActive, 3, rng);
    const double full = objective.cost(rp.problem, rp.controls);
    rp.problem.phase_weight_scale = 0.0;
    const double none = objective.cost(rp.problem, rp.controls);
    rp.problem.phase_weight_scale = 0.4;
    const double part = objective.cost(rp.problem, rp.controls);
    EXPECT_NEAR(part, none + 0.4 * (full - none), 1e-9 * std::max(1.0, std::abs(full)));
    EXPECT_GT(full, none);
  }
}

}  // namespace
}  // namespace standoff::guidance
