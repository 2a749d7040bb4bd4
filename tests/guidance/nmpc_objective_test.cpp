// The NMPC objective against the reference vectors (equations.md section 4) and against central
// finite differences on random problems.
#include "guidance/nmpc_objective.h"

#include <random>

#include <gtest/gtest.h>

#include "guidance/random_problems.h"
#include "support/test_data.h"

namespace standoff::guidance {
namespace {

struct VectorCase {
  NmpcOptions options;
  NmpcProblem problem;
  ControlSequence controls;
  nlohmann::json json;
};

VectorCase loadCase(int index) {
  const nlohmann::json all = test::loadJson("vectors/nmpc_vectors.json");
  const nlohmann::json& p = all.at("params");
  VectorCase c;
  c.json = all.at("cases").at(index);
  NmpcOptions& o = c.options;
  o = NmpcOptions::paperScenario();
  o.ts = p.at("Ts");
  o.horizon = p.at("N");
  o.v0 = p.at("v0");
  o.rd = p.at("rd");
  o.rc = p.at("rc");
  o.vmax = p.at("vmax");
  o.wmax = p.at("wmax");
  o.tau_v = p.at("tau_v");
  o.tau_w = p.at("tau_w");
  o.pr = p.at("pr");
  o.pd = p.at("pd");
  o.qr = p.at("qr");
  o.qd = p.at("qd");
  o.rv = p.at("rv");
  o.rw = p.at("rw");
  o.mu_v = p.at("mu_v");
  o.mu_w = p.at("mu_w");
  o.mu_c = p.at("mu_c");
  c.problem.x0 = test::toVector(c.json.at("x0"));
  c.problem.target_positions = test::toMatrix(c.json.at("target_pos")).transpose();
  PartnerPrediction partner;
  partner.positions = test::toMatrix(c.json.at("pair_pos")).transpose();
  c.problem.partners.push_back(partner);
  c.controls = test::toMatrix(c.json.at("U")).transpose();
  return c;
}

class NmpcVectorTest : public ::testing::TestWithParam<int> {};

TEST_P(NmpcVectorTest, EulerTrajectoryMatchesVector) {
  VectorCase c = loadCase(GetParam());
  NmpcObjective objective(c.options);
  objective.cost(c.problem, c.controls);
  const Eigen::MatrixXd expected = test::toMatrix(c.json.at("x_traj")).transpose();
  EXPECT_LT((objective.trajectory() - expected).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_P(NmpcVectorTest, CostMatchesVector) {
  VectorCase c = loadCase(GetParam());
  NmpcObjective objective(c.options);
  const double expected = c.json.at("J");
  EXPECT_NEAR(objective.cost(c.problem, c.controls), expected, 1e-9 * std::abs(expected));
}

TEST_P(NmpcVectorTest, AdjointGradientMatchesVector) {
  VectorCase c = loadCase(GetParam());
  NmpcObjective objective(c.options);
  ControlSequence gradient(2, c.options.horizon);
  const double cost = objective.costAndGradient(c.problem, c.controls, gradient);
  const Eigen::MatrixXd expected = test::toMatrix(c.json.at("dJdU")).transpose();
  EXPECT_NEAR(cost, c.json.at("J").get<double>(), 1e-9 * cost);
  EXPECT_LT((gradient - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST_P(NmpcVectorTest, GaussNewtonGradientMatchesVector) {
  VectorCase c = loadCase(GetParam());
  NmpcObjective objective(c.options);
  const int n = 2 * c.options.horizon;
  Eigen::VectorXd gradient(n);
  Eigen::MatrixXd hessian(n, n);
  objective.gaussNewton(c.problem, c.controls, gradient, hessian);
  const Eigen::MatrixXd expected = test::toMatrix(c.json.at("dJdU"));  // rows = k
  const Eigen::VectorXd flat =
      Eigen::Map<const Eigen::VectorXd>(Eigen::MatrixXd(expected.transpose()).data(), n);
  EXPECT_LT((gradient - flat).cwiseAbs().maxCoeff(), 1e-9 * flat.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(BothCases, NmpcVectorTest, ::testing::Values(0, 1));

// Relative error of the adjoint gradient vs central differences, per problem.
double worstGradientError(const NmpcOptions& options, RandomProblemKind kind, int n_uavs, int cases,
                          unsigned seed, const Eigen::Vector2d& wind = Eigen::Vector2d::Zero()) {
  std::mt19937 rng(seed);
  NmpcObjective objective(options);
  double worst = 0.0;
  for (int i = 0; i < cases; ++i) {
    RandomProblem rp = makeRandomProblem(options, kind, n_uavs, rng);
    rp.problem.wind = wind;
    // In wind, a gust of now decaying over the horizon too (it moves the whole trajectory).
    rp.problem.gust = 0.3 * Eigen::Vector2d(-wind.y(), wind.x());
    rp.problem.gust_decay = 0.85;
    ControlSequence gradient(2, options.horizon);
    objective.costAndGradient(rp.problem, rp.controls, gradient);
    ControlSequence fd(2, options.horizon);
    for (int k = 0; k < options.horizon; ++k) {
      for (int ch = 0; ch < 2; ++ch) {
        // Steps in proportion to the control scales (vmax : wmax = 50 : 1).
        const double h = ch == 0 ? 1e-3 : 2e-5;
        ControlSequence up = rp.controls, down = rp.controls;
        up(ch, k) += h;
        down(ch, k) -= h;
        fd(ch, k) = (objective.cost(rp.problem, up) - objective.cost(rp.problem, down)) / (2 * h);
      }
    }
    const double scale = std::max(1.0, fd.cwiseAbs().maxCoeff());
    worst = std::max(worst, (gradient - fd).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

TEST(NmpcObjectiveTest, GradientMatchesFiniteDifferencesWithPenaltiesInactive) {
  NmpcOptions options = NmpcOptions::paperScenario();
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 2, 100, 1), 1e-6);
}

TEST(NmpcObjectiveTest, GradientMatchesFiniteDifferencesWithAllPenaltiesActive) {
  NmpcOptions options = NmpcOptions::paperScenario();
  options.horizon = 6;
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 2, 100, 2), 1e-6);
}

TEST(NmpcObjectiveTest, GradientMatchesFiniteDifferencesWithExactLagPrediction) {
  NmpcOptions options;  // default scenario
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 2, 100, 3), 1e-6);
}

TEST(NmpcObjectiveTest, GradientMatchesFiniteDifferencesInWind) {
  // The wind drifts every predicted position; the adjoint must still see the true trajectory.
  NmpcOptions options;
  const Eigen::Vector2d wind(9.0, -5.0);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 2, 100, 11, wind), 1e-6);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 3, 100, 12, wind),
            1e-6);
  // The orbit-tangent cost-to-go follows the course over the ground in wind.
  options.terminal_cost = TerminalCost::OrbitTangent;
  options.pt = 1e6;
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 2, 100, 13, wind), 1e-6);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 3, 100, 14, wind),
            1e-6);
}

// The orbit-tangent cost-to-go of a one-step plan: J with it less J without it.
double tangentCost(const Eigen::Vector2d& wind, double psi) {
  NmpcOptions options;
  options.horizon = 1;
  options.pt = 1e6;
  NmpcProblem problem;
  problem.wind = wind;
  problem.x0 << 0.0, 0.0, psi, 40.0, 0.0;
  ControlSequence controls = ControlSequence::Constant(2, 1, 0.0);
  controls(0, 0) = 40.0;
  // Put the target so that the UAV sits due north of it (500 m) after the step: there the
  // counter-clockwise tangent points west (-x).
  const PredictionModel model = PredictionModel::fromOptions(options);
  PredictionModel windy = model;
  windy.wind = wind;
  const UavState x1 = windy.step(problem.x0, Control(40.0, 0.0));
  problem.target_positions = PositionSequence::Zero(2, 2);
  problem.target_positions.col(1) = x1.head<2>() - Eigen::Vector2d(0.0, 500.0);
  problem.target_positions.col(0) = problem.target_positions.col(1);
  options.terminal_cost = TerminalCost::OrbitTangent;
  NmpcObjective with(options);
  options.terminal_cost = TerminalCost::None;
  NmpcObjective without(options);
  return with.cost(problem, controls) - without.cost(problem, controls);
}

TEST(NmpcObjectiveTest, OrbitTangentTerminalCostInWindFollowsTheCourseNotTheHeading) {
  const Eigen::Vector2d north_wind(0.0, -8.0);
  // Across an 8 m/s north wind the aircraft must crab asin(8/40) = 11.5 deg into it (heading
  // north of west) for its course to follow the westward tangent: that costs nothing ...
  const double crab = M_PI - std::asin(8.0 / 40.0);
  EXPECT_NEAR(tangentCost(north_wind, crab), 0.0, 1e-6);
  // ... while heading along the tangent drifts south across it and pays 1 - cos(11.3 deg).
  const double drift = std::atan2(8.0, 40.0);
  EXPECT_NEAR(tangentCost(north_wind, M_PI), 1e6 * (1.0 - std::cos(drift)), 1.0);
  // In still air the heading is the course, as before the wind existed.
  EXPECT_NEAR(tangentCost(Eigen::Vector2d::Zero(), M_PI), 0.0, 1e-6);
  EXPECT_GT(tangentCost(Eigen::Vector2d::Zero(), crab), 1e3);
}

TEST(NmpcObjectiveTest, GeneralisedPhaseGradientMatchesFiniteDifferencesForThreeUavs) {
  NmpcOptions options;
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 3, 100, 4), 1e-6);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 3, 100, 5), 1e-6);
}

TEST(NmpcObjectiveTest, PaperPhaseGradientMatchesFiniteDifferencesForThreeUavs) {
  NmpcOptions options;
  options.phase_term = PhaseTerm::Paper;
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 3, 100, 7), 1e-6);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 3, 100, 8), 1e-6);
}

TEST(NmpcObjectiveTest, OrbitTangentTerminalCostGradientMatchesFiniteDifferences) {
  NmpcOptions options;
  options.terminal_cost = TerminalCost::OrbitTangent;
  options.pt = 1e6;  // large enough to dominate the other terms
  EXPECT_LT(worstGradientError(options, RandomProblemKind::NearOrbit, 2, 100, 9), 1e-6);
  EXPECT_LT(worstGradientError(options, RandomProblemKind::PenaltiesActive, 3, 100, 10), 1e-6);
}

// On the orbit, flying its CCW tangent: the terminal term is 0; flying the CW way it is 2 pt.
TEST(NmpcObjectiveTest, OrbitTangentTerminalCostIsZeroAlongTheCounterClockwiseTangent) {
  NmpcOptions options;
  options.horizon = 1;
  options.qr = options.pr = options.rv = options.rw = options.qd = options.pd = 0.0;
  options.terminal_cost = TerminalCost::OrbitTangent;
  options.pt = 3.0;
  NmpcProblem problem;
  problem.target_positions = PositionSequence::Zero(2, 2);
  problem.x0 << 500.0, -20.0, kPi / 2, 40.0, 0.0;  // x_1 = (500, 0), heading north
  ControlSequence u(2, 1);
  u << 40.0, 0.0;
  NmpcObjective objective(options);
  EXPECT_NEAR(objective.cost(problem, u), 0.0, 1e-12);
  problem.x0 << 500.0, 20.0, -kPi / 2, 40.0, 0.0;  // x_1 = (500, 0), heading south
  EXPECT_NEAR(objective.cost(problem, u), 2.0 * 3.0, 1e-12);
  options.terminal_cost = TerminalCost::None;
  EXPECT_NEAR(NmpcObjective(options).cost(problem, u), 0.0, 1e-12);
}

// Both phase terms are 1 - cos(gap - phi) times (|r||rp| / rd^2) for Paper and times 1 for
// Angular: equal on the standoff circle, but only Paper shrinks with the own radius.
TEST(NmpcObjectiveTest, AngularPhaseTermIsThePaperTermWithoutTheRadii) {
  NmpcOptions paper;
  paper.horizon = 1;
  paper.qr = paper.pr = paper.rv = paper.rw = paper.qd = 0.0;
  paper.pd = 2.0;  // J = d~_N^2
  paper.phase_term = PhaseTerm::Paper;
  NmpcOptions angular = paper;
  angular.phase_term = PhaseTerm::Angular;
  NmpcProblem problem;
  problem.target_positions = PositionSequence::Zero(2, 2);
  problem.x0 << 430.0, 0.0, kPi / 2, 40.0, 0.0;
  ControlSequence u(2, 1);
  u << 40.0, 0.0;
  NmpcObjective objective_paper(paper);
  NmpcObjective objective_angular(angular);
  objective_paper.cost(problem, u);
  const Eigen::Vector2d own = objective_paper.trajectory().col(1).head<2>();
  const double theta = std::atan2(own.y(), own.x());
  const double gap = 2.0, rp = 560.0;
  PartnerPrediction partner;
  partner.desired_phase_offset = kTwoPi / 3.0;
  partner.positions = PositionSequence::Zero(2, 2);
  partner.positions.col(1) = rp * Eigen::Vector2d(std::cos(theta + gap), std::sin(theta + gap));
  problem.partners.push_back(partner);
  const double one_minus_cos = 1.0 - std::cos(gap - kTwoPi / 3.0);
  const double paper_d = one_minus_cos * own.norm() * rp / (500.0 * 500.0);
  EXPECT_NEAR(objective_paper.cost(problem, u), paper_d * paper_d, 1e-12);
  EXPECT_NEAR(objective_angular.cost(problem, u), one_minus_cos * one_minus_cos, 1e-12);
}

class NmpcGaussNewtonTest : public ::testing::TestWithParam<TerminalCost> {};

TEST_P(NmpcGaussNewtonTest, GaussNewtonGradientEqualsAdjointGradient) {
  NmpcOptions options;
  options.terminal_cost = GetParam();
  options.pt = 1e6;
  std::mt19937 rng(6);
  NmpcObjective objective(options);
  const int n = 2 * options.horizon;
  for (int i = 0; i < 100; ++i) {
    RandomProblem rp = makeRandomProblem(options, RandomProblemKind::PenaltiesActive, 3, rng);
    ControlSequence adjoint(2, options.horizon);
    const double j1 = objective.costAndGradient(rp.problem, rp.controls, adjoint);
    Eigen::VectorXd gn(n);
    Eigen::MatrixXd hessian(n, n);
    const double j2 = objective.gaussNewton(rp.problem, rp.controls, gn, hessian);
    EXPECT_NEAR(j1, j2, 1e-12 * j1);
    const Eigen::Map<const Eigen::VectorXd> flat(adjoint.data(), n);
    EXPECT_LT((gn - flat).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, flat.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(TerminalCosts, NmpcGaussNewtonTest,
                         ::testing::Values(TerminalCost::None, TerminalCost::OrbitTangent));

TEST(NmpcObjectiveTest, PhaseTermOfTwoUavsIsThePapersInnerProduct) {
  NmpcOptions options = NmpcOptions::paperScenario();
  options.horizon = 1;
  options.qr = options.pr = options.rv = options.rw = 0.0;
  options.qd = 0.0;
  options.pd = 2.0;  // J = d~_N^2
  NmpcObjective objective(options);
  NmpcProblem problem;
  problem.x0 << 300, 400, 0.3, 40, 0.0;
  problem.target_positions = PositionSequence::Zero(2, 2);
  PartnerPrediction partner;
  partner.positions.resize(2, 2);
  partner.positions << -100, -120, 450, 480;
  problem.partners.push_back(partner);
  ControlSequence u(2, 1);
  u << 40, 0.0;
  const double cost = objective.cost(problem, u);
  const Eigen::Vector2d r = objective.trajectory().col(1).head<2>();
  const Eigen::Vector2d rp = partner.positions.col(1);
  const double d = (r.dot(rp) + r.norm() * rp.norm()) / (500.0 * 500.0);
  EXPECT_NEAR(cost, d * d, 1e-15);
}

}  // namespace
}  // namespace standoff::guidance
