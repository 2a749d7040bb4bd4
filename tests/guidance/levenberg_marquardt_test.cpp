// The Levenberg-Marquardt driver on its own, with a step model whose behaviour the test
// chooses: a separable quadratic J = 1/2 sum h (u - a)^2, whose Gauss-Newton model is exact. The
// driver's rules (box, held controls, Nielsen damping, stopping tests, evaluation counts) are
// checked here once for both NMPC step models.
#include "guidance/levenberg_marquardt.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace standoff::guidance {
namespace {

template <int AcceptEvaluations>
class QuadraticModel {
 public:
  static constexpr int kAcceptEvaluations = AcceptEvaluations;

  QuadraticModel(const ControlSequence& curvature, const ControlSequence& optimum)
      : h_(curvature), a_(optimum), g_(curvature.rows(), curvature.cols()) {}

  double linearise(const ControlSequence& u) {
    g_ = h_.cwiseProduct(u - a_);
    return cost(u);
  }
  Eigen::Map<const ControlSequence> gradient() const {
    return Eigen::Map<const ControlSequence>(g_.data(), 2, g_.cols());
  }
  double hessianDiagonal(int c, int k) const { return h_(c, k); }
  void solveStep(const ControlSequence& damping, const HeldMask& held, ControlSequence& step) {
    relative_damping.push_back(damping(0, 0) / h_(0, 0));
    held_seen.push_back(held);
    for (int k = 0; k < g_.cols(); ++k) {
      for (int c = 0; c < 2; ++c) {
        step(c, k) = held(c, k) ? 0.0 : -step_scale * g_(c, k) / (h_(c, k) + damping(c, k));
      }
    }
  }
  double predictedDecrease(const ControlSequence& s) const {
    return -(g_.cwiseProduct(s).sum() + 0.5 * h_.cwiseProduct(s.cwiseProduct(s)).sum());
  }
  double evaluateTrial(const ControlSequence& trial) {
    return reject_every_trial ? std::numeric_limits<double>::infinity() : cost(trial);
  }
  double accept(const ControlSequence& u, double /*trial_cost*/) {
    ++accepts;
    return linearise(u);
  }

  // What the test sets.
  bool reject_every_trial = false;
  double step_scale = 1.0;  // the step the model hands back, as a multiple of the true one
  // What the driver did.
  std::vector<double> relative_damping;  // of u_0's speed, one per solveStep
  std::vector<HeldMask> held_seen;
  int accepts = 0;

 private:
  double cost(const ControlSequence& u) const {
    return 0.5 * h_.cwiseProduct((u - a_).cwiseProduct(u - a_)).sum();
  }
  ControlSequence h_, a_, g_;
};

NmpcOptions smallOptions(bool hard_limits) {
  NmpcOptions options;
  options.horizon = 4;
  options.hard_limits = hard_limits;
  return options;
}

struct Quadratic {
  ControlSequence curvature{2, 4};
  ControlSequence optimum{2, 4};
  ControlSequence start{2, 4};
};

// Curvatures of the NMPC's magnitude (speed terms ~1e2, turn-rate terms ~1e6), the optimum
// inside the box, the start at the nominal controls.
Quadratic insideTheBox(const NmpcOptions& options) {
  Quadratic q;
  for (int k = 0; k < 4; ++k) {
    q.curvature.col(k) << 1e2 * (1 + k), 1e6 / (1 + k);
    q.optimum.col(k) << options.v0 + 0.5 * options.vmax * std::sin(k + 1.0),
        0.5 * options.wmax * std::cos(k + 1.0);
    q.start.col(k) << options.v0, 0.0;
  }
  return q;
}

TEST(NmpcLevenbergMarquardtTest, ReachesTheMinimumOfAQuadraticInsideTheBox) {
  const NmpcOptions options = smallOptions(true);
  const Quadratic q = insideTheBox(options);
  QuadraticModel<1> model(q.curvature, q.optimum);
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  const NmpcResult result = driver.solve(model, u);
  EXPECT_EQ(result.status, SolveStatus::Converged);
  EXPECT_LT(result.cost, 1e-9 * result.initial_cost);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(u(0, k), q.optimum(0, k), 1e-6 * options.vmax) << k;
    EXPECT_NEAR(u(1, k), q.optimum(1, k), 1e-6 * options.wmax) << k;
  }
}

TEST(NmpcLevenbergMarquardtTest, AnExactModelShrinksTheDampingByNielsensFloorOfAThird) {
  // The quadratic model predicts the decrease exactly: gain ratio 1, so Nielsen's factor
  // max(1/3, 1 - (2 * 1 - 1)^3) is 1/3 after every accepted step.
  const NmpcOptions options = smallOptions(true);
  const Quadratic q = insideTheBox(options);
  QuadraticModel<1> model(q.curvature, q.optimum);
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  driver.solve(model, u);
  ASSERT_GE(model.relative_damping.size(), 3u);
  EXPECT_DOUBLE_EQ(model.relative_damping[0], options.lm_initial_damping);
  EXPECT_NEAR(model.relative_damping[1] / model.relative_damping[0], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(model.relative_damping[2] / model.relative_damping[1], 1.0 / 3.0, 1e-6);
}

TEST(NmpcLevenbergMarquardtTest, RejectedTrialsGrowTheDampingFasterUntilStepTooSmall) {
  const NmpcOptions options = smallOptions(true);
  const Quadratic q = insideTheBox(options);
  QuadraticModel<1> model(q.curvature, q.optimum);
  model.reject_every_trial = true;
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  const NmpcResult result = driver.solve(model, u);
  EXPECT_EQ(result.status, SolveStatus::StepTooSmall);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_EQ(u, q.start);  // nothing accepted, the start returned
  EXPECT_EQ(result.cost, result.initial_cost);
  const std::vector<double>& d = model.relative_damping;
  ASSERT_GE(d.size(), 3u);
  EXPECT_EQ(result.cost_evaluations, 1 + static_cast<int>(d.size()));  // one per trial
  for (size_t i = 1; i < d.size(); ++i) {
    EXPECT_NEAR(d[i] / d[i - 1], std::pow(2.0, static_cast<double>(i)), 1e-9) << i;
  }
  EXPECT_LE(d.back(), LevenbergMarquardt::kMaxDamping);
  EXPECT_GT(d.back() * std::pow(2.0, static_cast<double>(d.size())),
            LevenbergMarquardt::kMaxDamping);
}

TEST(NmpcLevenbergMarquardtTest, ANegligibleStepIsConvergenceWithoutATrial) {
  const NmpcOptions options = smallOptions(true);
  const Quadratic q = insideTheBox(options);
  QuadraticModel<1> model(q.curvature, q.optimum);
  model.step_scale = 1e-16;  // the gradient is far from zero, but the model offers no step
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  const NmpcResult result = driver.solve(model, u);
  EXPECT_EQ(result.status, SolveStatus::Converged);
  EXPECT_EQ(result.cost_evaluations, 1);
  EXPECT_EQ(model.relative_damping.size(), 1u);
  EXPECT_EQ(u, q.start);
}

TEST(NmpcLevenbergMarquardtTest, AControlPushedOutwardAtItsBoundIsHeldThere) {
  const NmpcOptions options = smallOptions(true);
  Quadratic q = insideTheBox(options);
  const double upper = options.v0 + options.vmax;
  q.optimum(0, 1) = upper + 5.0;  // the cost wants u_1's speed beyond the box
  q.start(0, 1) = upper;
  QuadraticModel<1> model(q.curvature, q.optimum);
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  const NmpcResult result = driver.solve(model, u);
  EXPECT_EQ(result.status, SolveStatus::Converged);  // the projected gradient leaves it out
  EXPECT_EQ(u(0, 1), upper);
  ASSERT_FALSE(model.held_seen.empty());
  for (const HeldMask& held : model.held_seen) {
    EXPECT_TRUE(held(0, 1));
    EXPECT_EQ(held.count(), 1);  // the free controls are not held
  }
  EXPECT_NEAR(u(0, 2), q.optimum(0, 2), 1e-6 * options.vmax);
}

TEST(NmpcLevenbergMarquardtTest, WithoutHardLimitsTheBoxHoldsNothing) {
  const NmpcOptions options = smallOptions(false);
  Quadratic q = insideTheBox(options);
  const double upper = options.v0 + options.vmax;
  q.optimum(0, 1) = upper + 5.0;
  q.start(0, 1) = upper;
  QuadraticModel<1> model(q.curvature, q.optimum);
  LevenbergMarquardt driver(options);
  ControlSequence u = q.start;
  driver.solve(model, u);
  for (const HeldMask& held : model.held_seen) EXPECT_EQ(held.count(), 0);
  EXPECT_NEAR(u(0, 1), upper + 5.0, 1e-6 * options.vmax);
}

TEST(NmpcLevenbergMarquardtTest, AcceptedStepsCostTheRolloutsTheModelDeclares) {
  // The dense model relinearises with a new rollout (1), the Riccati model keeps the trial's
  // (0): the same iterations, the counts apart by one per accepted step that relinearised.
  const NmpcOptions options = smallOptions(true);
  const Quadratic q = insideTheBox(options);
  QuadraticModel<1> relinearising(q.curvature, q.optimum);
  QuadraticModel<0> keeping(q.curvature, q.optimum);
  LevenbergMarquardt driver(options);
  ControlSequence u1 = q.start, u0 = q.start;
  const NmpcResult r1 = driver.solve(relinearising, u1);
  const NmpcResult r0 = driver.solve(keeping, u0);
  EXPECT_EQ(r1.iterations, r0.iterations);
  EXPECT_EQ(u1, u0);
  ASSERT_GT(relinearising.accepts, 0);
  EXPECT_EQ(relinearising.accepts, keeping.accepts);
  EXPECT_EQ(r1.cost_evaluations - r0.cost_evaluations, relinearising.accepts);
}

}  // namespace
}  // namespace standoff::guidance
