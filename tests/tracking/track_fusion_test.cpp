#include "tracking/track_fusion.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "support/test_data.h"

namespace standoff::tracking {
namespace {

nlohmann::json fusionVector() {
  return test::loadJson("vectors/radar_fusion_vectors.json")["fusion"];
}

Track vectorTrack(int which) {
  const auto f = fusionVector();
  const std::string n = std::to_string(which);
  return Track{test::toVector(f["x" + n]), test::toMatrix(f["P" + n])};
}

::testing::AssertionResult matchesRelative(const Eigen::MatrixXd& actual,
                                           const Eigen::MatrixXd& expected, double tol) {
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    for (Eigen::Index j = 0; j < expected.cols(); ++j)
      if (std::abs(actual(i, j) - expected(i, j)) > tol * std::abs(expected(i, j)))
        return ::testing::AssertionFailure()
               << "(" << i << "," << j << "): " << actual(i, j) << " vs " << expected(i, j);
  return ::testing::AssertionSuccess();
}

// M1 >= M2 in the positive semi-definite sense (up to rounding).
bool dominates(const TargetMatrix& M1, const TargetMatrix& M2) {
  const Eigen::SelfAdjointEigenSolver<TargetMatrix> eig(M1 - M2);
  return eig.eigenvalues().minCoeff() >= -1e-9 * M1.norm();
}

// A random symmetric positive definite matrix with eigenvalues in [1, 20].
TargetMatrix randomCovariance(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  TargetMatrix A;
  for (int i = 0; i < 36; ++i) A(i) = n(rng);
  const Eigen::HouseholderQR<TargetMatrix> qr(A);
  const TargetMatrix Qm = qr.householderQ();
  TargetVector d;
  for (int i = 0; i < 6; ++i) d(i) = 1.0 + 19.0 * std::abs(std::sin(n(rng)));
  return Qm * d.asDiagonal() * Qm.transpose();
}

TEST(FuseTwoTracks, StateMatchesVector) {
  const Track fused = fuseTwoTracks(vectorTrack(1), vectorTrack(2));
  EXPECT_TRUE(matchesRelative(fused.x, test::toVector(fusionVector()["x_fused"]), 1e-9));
}

TEST(FuseTwoTracks, CovarianceMatchesVector) {
  const Track fused = fuseTwoTracks(vectorTrack(1), vectorTrack(2));
  EXPECT_TRUE(matchesRelative(fused.P, test::toMatrix(fusionVector()["P_fused"]), 1e-9));
  EXPECT_NEAR(fused.P.trace(), 23.78, 0.01);
  EXPECT_LT(fused.P.trace(), std::min(vectorTrack(1).P.trace(), vectorTrack(2).P.trace()));
}

TEST(FuseTwoTracks, SeedPlusSignFormulaWouldNotMatch) {
  const Track a = vectorTrack(1), b = vectorTrack(2);
  const TargetMatrix seed = a.P + a.P * (a.P + b.P).inverse() * a.P;  // eq 24 as printed
  EXPECT_TRUE(matchesRelative(seed, test::toMatrix(fusionVector()["P_seed_formula_WRONG"]), 1e-9));
  EXPECT_NEAR(seed.trace(), 110.98, 0.01);
  EXPECT_FALSE(matchesRelative(seed, fuseTwoTracks(a, b).P, 1e-3));
}

TEST(FuseTwoTracks, EqualsInformationFormAndIsSymmetric) {
  const Track a = vectorTrack(1), b = vectorTrack(2);
  const Track fused = fuseTwoTracks(a, b);
  const TargetMatrix info_form = (a.P.inverse() + b.P.inverse()).inverse();
  EXPECT_TRUE(fused.P.isApprox(info_form, 1e-12));
  EXPECT_EQ(fused.P, fused.P.transpose());
}

TEST(FuseTwoTracks, IsSymmetricInItsArguments) {
  const Track ab = fuseTwoTracks(vectorTrack(1), vectorTrack(2));
  const Track ba = fuseTwoTracks(vectorTrack(2), vectorTrack(1));
  EXPECT_TRUE(ab.x.isApprox(ba.x, 1e-12));
  EXPECT_TRUE(ab.P.isApprox(ba.P, 1e-12));
}

TEST(FuseTwoTracks, NonPositiveDefinitePartnerLeavesOwnTrack) {
  Track bad = vectorTrack(2);
  bad.P = -vectorTrack(1).P * 2.0;
  const Track fused = fuseTwoTracks(vectorTrack(1), bad);
  EXPECT_EQ(fused.x, vectorTrack(1).x);
}

TEST(CovarianceIntersection, FusedTraceIsNoLargerThanEitherInput) {
  const Track a = vectorTrack(1), b = vectorTrack(2);
  double w = -1;
  const Track fused = covarianceIntersection(a, b, {}, &w);
  EXPECT_GT(w, 0.0);
  EXPECT_LT(w, 1.0);
  EXPECT_LE(fused.P.trace(), std::min(a.P.trace(), b.P.trace()) + 1e-12);
  // ...but never as small as the independent-tracks formula: CI assumes nothing.
  EXPECT_GT(fused.P.trace(), fuseTwoTracks(a, b).P.trace());
}

TEST(CovarianceIntersection, ChosenWeightMinimisesTheTrace) {
  const Track a = vectorTrack(1), b = vectorTrack(2);
  double w = 0;
  const double best = covarianceIntersection(a, b, {}, &w).P.trace();
  for (double other = 0.0; other <= 1.0; other += 0.01) {
    const TargetMatrix P = (other * a.P.inverse() + (1 - other) * b.P.inverse()).inverse();
    EXPECT_LE(best, P.trace() + 1e-6) << "w=" << other;
  }
}

TEST(CovarianceIntersection, DeterminantCriterionMinimisesTheDeterminant) {
  const Track a = vectorTrack(1), b = vectorTrack(2);
  FusionOptions o;
  o.criterion = IntersectionCriterion::MinimiseDeterminant;
  const double best = covarianceIntersection(a, b, o).P.determinant();
  for (double other = 0.0; other <= 1.0; other += 0.01) {
    const TargetMatrix P = (other * a.P.inverse() + (1 - other) * b.P.inverse()).inverse();
    EXPECT_LE(best, P.determinant() * (1 + 1e-6)) << "w=" << other;
  }
}

TEST(CovarianceIntersection, MuchBetterTrackWinsOutright) {
  Track good = vectorTrack(1), poor = vectorTrack(2);
  poor.P *= 1e4;
  double w = 0;
  const Track fused = covarianceIntersection(good, poor, {}, &w);
  EXPECT_EQ(w, 1.0);
  EXPECT_TRUE(fused.x.isApprox(good.x, 1e-12));
}

TEST(CovarianceIntersection, IsConsistentForAnyCrossCorrelation) {
  // Errors e1, e2 with cross-covariance C = rho * sqrt-ish coupling; the actual covariance of
  // the fused error W1 e1 + W2 e2 must never exceed the CI bound.
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const TargetMatrix P1 = randomCovariance(rng), P2 = randomCovariance(rng);
    const TargetMatrix L1 = Eigen::LLT<TargetMatrix>(P1).matrixL();
    const TargetMatrix L2 = Eigen::LLT<TargetMatrix>(P2).matrixL();
    for (double rho : {-0.9, 0.0, 0.5, 0.99}) {
      const TargetMatrix C = rho * L1 * L2.transpose();  // a valid joint covariance
      double w = 0;
      const Track fused =
          covarianceIntersection({TargetVector::Zero(), P1}, {TargetVector::Zero(), P2}, {}, &w);
      const TargetMatrix W1 = fused.P * (w * P1.inverse());
      const TargetMatrix W2 = fused.P * ((1 - w) * P2.inverse());
      const TargetMatrix actual = W1 * P1 * W1.transpose() + W2 * P2 * W2.transpose() +
                                  W1 * C * W2.transpose() + W2 * C.transpose() * W1.transpose();
      EXPECT_TRUE(dominates(fused.P, actual)) << "trial " << trial << " rho " << rho;
    }
  }
}

TEST(FuseTracks, NoPartnersReturnsOwnTrack) {
  const Track own = vectorTrack(1);
  const Track fused = fuseTracks(own, {});
  EXPECT_EQ(fused.x, own.x);
  EXPECT_EQ(fused.P, own.P);
}

TEST(FuseTracks, RepeatedFusionWithTheSameInformationDoesNotShrinkCovariance) {
  // Fusing a track with copies of itself adds no information: CI must return it unchanged,
  // where the independent-tracks formula would halve P at every application.
  Track own = vectorTrack(1);
  const Track original = own;
  for (int i = 0; i < 10; ++i) own = fuseTracks(own, {own, own, own});
  EXPECT_TRUE(own.P.isApprox(original.P, 1e-9));
  EXPECT_TRUE(own.x.isApprox(original.x, 1e-9));
  Track naive = original;
  for (int i = 0; i < 10; ++i) naive = fuseTwoTracks(naive, naive);
  EXPECT_LT(naive.P.trace(), original.P.trace() / 1000);
}

TEST(FuseTracks, ThreePartnersImproveOnTheBestSingleTrack) {
  std::mt19937_64 rng(3);
  const Track own{TargetVector::Zero(), randomCovariance(rng)};
  const std::vector<Track> partners = {{TargetVector::Ones(), randomCovariance(rng)},
                                       {-TargetVector::Ones(), randomCovariance(rng)},
                                       {TargetVector::Constant(0.5), randomCovariance(rng)}};
  const Track fused = fuseTracks(own, partners);
  double best = own.P.trace();
  for (const Track& p : partners) best = std::min(best, p.P.trace());
  EXPECT_LE(fused.P.trace(), best + 1e-9);
  EXPECT_EQ(Eigen::LLT<TargetMatrix>(fused.P).info(), Eigen::Success);
  EXPECT_EQ(fused.P, fused.P.transpose());
}

TEST(FuseTracks, StaysConsistentWhenAllTracksShareOneError) {
  // Every track carries the SAME error e ~ N(0, P) (fully correlated) and claims a consistent
  // covariance >= P. Any fusion of them then has error e, i.e. actual covariance exactly P:
  // the fused bound must not go below it. The independent-tracks formula does.
  std::mt19937_64 rng(8);
  const TargetMatrix P = randomCovariance(rng);
  const Track own{TargetVector::Zero(), P * 1.2};
  const std::vector<Track> partners = {
      {TargetVector::Zero(), P}, {TargetVector::Zero(), P * 1.5}, {TargetVector::Zero(), P * 2.0}};
  EXPECT_TRUE(dominates(fuseTracks(own, partners).P, P));
  Track naive = own;
  for (const Track& partner : partners) naive = fuseTwoTracks(naive, partner);
  EXPECT_FALSE(dominates(naive.P, P));
}

TEST(FusionOptions, ValidateNamesTheBadField) {
  FusionOptions o;
  EXPECT_EQ(o.validate(), "");
  o.weight_tolerance = 0;
  EXPECT_NE(o.validate().find("weight_tolerance"), std::string::npos);
}

}  // namespace
}  // namespace standoff::tracking
