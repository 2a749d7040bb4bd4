#include "tracking/singer_model.h"

#include <cmath>
#include <ostream>
#include <string>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "support/test_data.h"

namespace standoff::tracking {
namespace {

// |a - b| <= tol * |b| elementwise, with an absolute floor for the exact zeros of the blocks.
::testing::AssertionResult matchesRelative(const Eigen::MatrixXd& actual,
                                           const Eigen::MatrixXd& expected, double tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      const double err = std::abs(actual(i, j) - expected(i, j));
      if (err > tol * std::abs(expected(i, j)) + 1e-300)
        return ::testing::AssertionFailure()
               << "(" << i << "," << j << "): " << actual(i, j) << " vs " << expected(i, j)
               << " rel err " << err / std::abs(expected(i, j));
    }
  return ::testing::AssertionSuccess();
}

// Independent reference: Van Loan's method with Eigen's matrix exponential. With
// M = [[-A, B q B^T], [0, A^T]] Ts, expm(M) = [[., G12], [0, G22]], F = G22^T, Q = F G12.
SingerAxisMatrix vanLoanQ(double Ts, double alpha, double sigma_a) {
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, 0, 1, 0, 0, -alpha;
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  W(2, 2) = 2.0 * alpha * sigma_a * sigma_a;
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  M.topLeftCorner<3, 3>() = -A * Ts;
  M.topRightCorner<3, 3>() = W * Ts;
  M.bottomRightCorner<3, 3>() = A.transpose() * Ts;
  const Eigen::Matrix<double, 6, 6> E = M.exp();
  const Eigen::Matrix3d F = E.bottomRightCorner<3, 3>().transpose();
  return F * E.topRightCorner<3, 3>();
}

class SingerVectorSet : public ::testing::TestWithParam<int> {};

TEST_P(SingerVectorSet, TransitionMatchesVectorToOnePartInBillion) {
  const auto set = test::loadJson("vectors/singer_vectors.json")["sets"][GetParam()];
  const Eigen::MatrixXd F = singerTransition(set["Ts"], set["alpha"]);
  EXPECT_TRUE(matchesRelative(F, test::toMatrix(set["F"]), 1e-9)) << set["name"];
}

TEST_P(SingerVectorSet, ProcessNoiseMatchesVectorToOnePartInBillion) {
  const auto set = test::loadJson("vectors/singer_vectors.json")["sets"][GetParam()];
  const Eigen::MatrixXd Q = singerProcessNoise(set["Ts"], set["alpha"], set["sigma_a"]);
  EXPECT_TRUE(matchesRelative(Q, test::toMatrix(set["Q"]), 1e-9)) << set["name"];
}

// paper_table1, matlab_doc_check, fast_maneuver, stress_small_alphaT.
INSTANTIATE_TEST_SUITE_P(AllFourSets, SingerVectorSet, ::testing::Values(0, 1, 2, 3));

TEST(SingerModel, VectorFileHoldsTheFourExpectedSets) {
  const auto sets = test::loadJson("vectors/singer_vectors.json")["sets"];
  ASSERT_EQ(sets.size(), 4u);
  EXPECT_EQ(sets[3]["name"].get<std::string>(), "stress_small_alphaT");
}

struct SingerCase {
  double Ts;
  double alpha;
  double sigma_a;
};

void PrintTo(const SingerCase& c, std::ostream* os) {
  *os << "{Ts=" << c.Ts << ", alpha=" << c.alpha << ", sigma_a=" << c.sigma_a << "}";
}

class SingerVanLoan : public ::testing::TestWithParam<SingerCase> {};

TEST_P(SingerVanLoan, ProcessNoiseAgreesWithVanLoanMatrixExponential) {
  const SingerCase c = GetParam();
  const Eigen::MatrixXd Q = singerAxisProcessNoise(c.Ts, c.alpha, c.sigma_a);
  EXPECT_TRUE(matchesRelative(Q, vanLoanQ(c.Ts, c.alpha, c.sigma_a), 1e-9))
      << "Ts=" << c.Ts << " alpha=" << c.alpha << " m=" << c.alpha * c.Ts;
}

TEST_P(SingerVanLoan, TransitionAgreesWithMatrixExponential) {
  const SingerCase c = GetParam();
  Eigen::Matrix3d A;
  A << 0, 1, 0, 0, 0, 1, 0, 0, -c.alpha;
  const Eigen::Matrix3d expected = (A * c.Ts).exp();
  EXPECT_TRUE(matchesRelative(singerAxisTransition(c.Ts, c.alpha), expected, 1e-9));
}

// Cover both branches and both sides of the series/closed-form switch (m = 0.5).
INSTANTIATE_TEST_SUITE_P(SeveralAlphaTs, SingerVanLoan,
                         ::testing::Values(SingerCase{0.5, 0.6, 0.66}, SingerCase{0.1, 0.01, 1.0},
                                           SingerCase{1.0, 1e-6, 2.0}, SingerCase{0.5, 0.0999, 1.0},
                                           SingerCase{0.5, 0.9999, 1.0},
                                           SingerCase{0.5, 1.0001, 1.0}, SingerCase{2.0, 0.1, 1.0},
                                           SingerCase{0.1, 2.0, 3.0}, SingerCase{1.0, 5.0, 0.5},
                                           SingerCase{0.01, 0.6, 0.66}));

TEST(SingerModel, SeriesAndClosedFormAgreeAtTheSwitchPoint) {
  const double Ts = 1.0;
  const Eigen::MatrixXd below = singerAxisProcessNoise(Ts, kSingerSeriesThreshold * (1 - 1e-12), 1);
  const Eigen::MatrixXd above = singerAxisProcessNoise(Ts, kSingerSeriesThreshold * (1 + 1e-12), 1);
  EXPECT_TRUE(matchesRelative(below, above, 1e-10));
}

TEST(SingerModel, SmallStepProcessNoiseApproachesWhiteJerkLimit) {
  // Q ~ 2 alpha sigma^2 [[T^5/20, T^4/8, T^3/6], [., T^3/3, T^2/2], [., ., T]] as T -> 0.
  const double T = 1e-3;
  const double alpha = 0.6;
  const double sigma = 0.66;
  const double q = 2 * alpha * sigma * sigma;
  Eigen::Matrix3d limit;
  limit << std::pow(T, 5) / 20, std::pow(T, 4) / 8, std::pow(T, 3) / 6,  //
      std::pow(T, 4) / 8, std::pow(T, 3) / 3, T * T / 2,                 //
      std::pow(T, 3) / 6, T * T / 2, T;
  EXPECT_TRUE(matchesRelative(singerAxisProcessNoise(T, alpha, sigma), q * limit, 2e-3));
}

TEST(SingerModel, ProcessNoiseIsPositiveDefiniteForTinyAlphaTs) {
  const Eigen::Matrix3d Q = singerAxisProcessNoise(0.1, 1e-4, 1.0);
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(Q).info(), Eigen::Success);
}

TEST(SingerModel, ZeroAlphaGivesConstantAccelerationTransitionAndNoNoise) {
  const Eigen::Matrix3d F = singerAxisTransition(0.5, 0.0);
  EXPECT_DOUBLE_EQ(F(0, 2), 0.125);
  EXPECT_DOUBLE_EQ(F(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(F(2, 2), 1.0);
  EXPECT_TRUE(singerAxisProcessNoise(0.5, 0.0, 1.0).isZero(0.0));
}

TEST(SingerModel, StationaryAccelerationVarianceIsSigmaSquared) {
  // Over a long step the acceleration forgets its start: Q33 -> sigma_a^2.
  EXPECT_NEAR(singerAxisProcessNoise(100.0, 0.6, 0.66)(2, 2), 0.66 * 0.66, 1e-12);
}

TEST(SingerModel, InvalidInputGivesNaN) {
  EXPECT_TRUE(singerTransition(-1.0, 0.6).hasNaN());
  EXPECT_TRUE(singerProcessNoise(0.5, -0.1, 1.0).hasNaN());
}

TEST(SingerModel, SeedFormulaForQ12WouldBeIndefinite) {
  // The seed's q12 = alpha (l + 1 - 1/l - 2m + m^2) at Table 1; equations.md: -1.5797 vs +0.00336.
  const double alpha = 0.6, Ts = 0.5, sigma = 0.66, m = alpha * Ts, l = std::exp(-2 * m);
  const double seed_q12 =
      sigma * sigma / std::pow(alpha, 4) * alpha * (l + 1 - 1 / l - 2 * m + m * m);
  Eigen::Matrix3d Q = singerAxisProcessNoise(Ts, alpha, sigma);
  EXPECT_NEAR(Q(0, 1), 3.3600230649e-3, 1e-13);
  Q(0, 1) = Q(1, 0) = seed_q12;
  EXPECT_NE(Eigen::LLT<Eigen::Matrix3d>(Q).info(), Eigen::Success);
}

}  // namespace
}  // namespace standoff::tracking
