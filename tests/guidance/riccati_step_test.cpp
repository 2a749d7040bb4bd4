// RiccatiStep against the dense normal equations it replaces: at one linearisation point the
// gradient, the Hessian's diagonal, the damped step with controls held and the predicted
// decrease equal what the dense LM forms from NmpcObjective::gaussNewton and solves with LDLT.
#include "guidance/riccati_step.h"

#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "guidance/nmpc_objective.h"
#include "guidance/random_problems.h"

namespace standoff::guidance {
namespace {

struct DenseModel {
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

class RiccatiStepTest : public ::testing::TestWithParam<std::tuple<int, TerminalCost>> {};

TEST_P(RiccatiStepTest, MatchesTheDenseGaussNewtonSystem) {
  NmpcOptions options;
  options.horizon = std::get<0>(GetParam());
  options.terminal_cost = std::get<1>(GetParam());
  options.pt = 1e6;
  const int n = options.horizon;
  NmpcObjective objective(options);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    const RandomProblemKind kind =
        i % 2 ? RandomProblemKind::PenaltiesActive : RandomProblemKind::NearOrbit;
    const RandomProblem rp = makeRandomProblem(options, kind, 2 + i % 2, rng);
    DenseModel dense{Eigen::VectorXd(2 * n), Eigen::MatrixXd(2 * n, 2 * n)};
    const double dense_cost =
        objective.gaussNewton(rp.problem, rp.controls, dense.gradient, dense.hessian);
    StageModel stages(n);
    const double stage_cost = objective.stageModel(rp.problem, rp.controls, stages);
    EXPECT_NEAR(stage_cost, dense_cost, 1e-12 * dense_cost);

    RiccatiStep riccati(objective.model(), n);
    riccati.linearise(stages);
    const double g_scale = dense.gradient.cwiseAbs().maxCoeff();
    const double h_scale = dense.hessian.diagonal().cwiseAbs().maxCoeff();
    for (int j = 0; j < 2 * n; ++j) {
      EXPECT_NEAR(riccati.gradient()(j % 2, j / 2), dense.gradient(j), 1e-10 * g_scale) << j;
      EXPECT_NEAR(riccati.hessianDiagonal()(j % 2, j / 2), dense.hessian(j, j), 1e-10 * h_scale)
          << j;
    }

    // A damped system with about a quarter of the controls held, as the dense LM builds it.
    const double damping = 1e-3 * (1 + i);
    RiccatiStep::HeldMask held(2, n);
    ControlSequence extra(2, n);
    Eigen::MatrixXd system = dense.hessian;
    Eigen::VectorXd rhs = -dense.gradient;
    for (int j = 0; j < 2 * n; ++j) {
      held(j % 2, j / 2) = unit(rng) < 0.25;
      extra(j % 2, j / 2) = damping * dense.hessian(j, j) + 1e-6;
      if (held(j % 2, j / 2)) {
        system.row(j).setZero();
        system.col(j).setZero();
        system(j, j) = 1.0;
        rhs(j) = 0.0;
      } else {
        system(j, j) += extra(j % 2, j / 2);
      }
    }
    const Eigen::VectorXd expected = system.ldlt().solve(rhs);
    ControlSequence step(2, n);
    riccati.solve(stages, extra, held, step);
    const double s_scale = expected.cwiseAbs().maxCoeff();
    for (int j = 0; j < 2 * n; ++j) {
      EXPECT_NEAR(step(j % 2, j / 2), expected(j), 1e-7 * s_scale) << "problem " << i << " " << j;
      if (held(j % 2, j / 2)) {
        EXPECT_EQ(step(j % 2, j / 2), 0.0);
      }
    }

    Eigen::VectorXd flat(2 * n);
    for (int j = 0; j < 2 * n; ++j) flat(j) = step(j % 2, j / 2);
    const double predicted = -(dense.gradient.dot(flat) + 0.5 * flat.dot(dense.hessian * flat));
    EXPECT_NEAR(riccati.predictedDecrease(stages, step), predicted, 1e-9 * std::abs(predicted));
  }
}

INSTANTIATE_TEST_SUITE_P(HorizonsAndTerminalCosts, RiccatiStepTest,
                         ::testing::Combine(::testing::Values(1, 4, 16, 32, 64),
                                            ::testing::Values(TerminalCost::None,
                                                              TerminalCost::OrbitTangent)));

}  // namespace
}  // namespace standoff::guidance
