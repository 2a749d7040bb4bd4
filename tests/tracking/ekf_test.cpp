#include "tracking/ekf.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "tracking/angles.h"
#include "tracking/radar.h"
#include "tracking/singer_model.h"
#include "tracking/singer_truth.h"

namespace standoff::tracking {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Eigen::Matrix2d kR = radarNoiseCovariance(RadarOptions{});

Measurement exactMeasurement(const Eigen::Vector2d& target, const Eigen::Vector2d& uav) {
  const Eigen::Vector2d d = target - uav;
  return {d.norm(), std::atan2(d.y(), d.x())};
}

bool symmetricPositiveDefinite(const TargetMatrix& P) {
  return (P - P.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * P.cwiseAbs().maxCoeff() &&
         Eigen::LLT<TargetMatrix>(P).info() == Eigen::Success;
}

// A filter that has absorbed a few exact measurements of a target resting at the origin.
Ekf settledFilter(const EkfOptions& options) {
  Ekf ekf(options);
  const Eigen::Vector2d uav(500, 0);
  for (int k = 0; k < 20; ++k) {
    ekf.predict();
    ekf.update(exactMeasurement({0, 0}, uav), uav, kR);
  }
  return ekf;
}

TEST(EkfOptions, DefaultsAreValid) { EXPECT_EQ(EkfOptions{}.validate(), ""); }

TEST(EkfOptions, ValidateNamesTheBadField) {
  EkfOptions o;
  o.Ts = 0;
  EXPECT_NE(o.validate().find("Ts"), std::string::npos);
  o = EkfOptions{};
  o.gate_probability = 1.0;
  EXPECT_NE(o.validate().find("gate_probability"), std::string::npos);
  o = EkfOptions{};
  o.init_velocity_sigma_mps = kNaN;
  EXPECT_NE(o.validate().find("init_velocity_sigma_mps"), std::string::npos);
  EXPECT_THROW(Ekf{o}, std::invalid_argument);
}

TEST(ChiSquare, TwoDofQuantileIsClosedForm) {
  EXPECT_NEAR(chiSquare2DofQuantile(0.95), 5.991464547107979, 1e-12);
  EXPECT_NEAR(chiSquare2DofQuantile(0.9999), 18.420680743952367, 1e-9);
}

TEST(Ekf, UsesTheSingerMatricesOfItsOptions) {
  const Ekf ekf(EkfOptions{});
  EXPECT_TRUE(ekf.transition().isApprox(singerTransition(0.5, 0.6)));
  EXPECT_TRUE(ekf.processNoise().isApprox(singerProcessNoise(0.5, 0.6, 0.66)));
}

TEST(Ekf, PredictBeforeInitialisationDoesNothing) {
  Ekf ekf(EkfOptions{});
  ekf.predict();
  EXPECT_FALSE(ekf.initialised());
  EXPECT_TRUE(ekf.state().isZero(0.0));
}

TEST(Ekf, FirstUpdateInitialisesFromPolarMeasurement) {
  EkfOptions o;
  o.init_velocity_sigma_mps = 8;
  o.init_acceleration_sigma_mps2 = 1.5;
  Ekf ekf(o);
  const Eigen::Vector2d uav(100, 50);
  const double r = 500, phi = 2.5;
  EXPECT_EQ(ekf.update({r, phi}, uav, kR), UpdateStatus::Initialised);
  ASSERT_TRUE(ekf.initialised());
  EXPECT_NEAR(ekf.state()(0), 100 + r * std::cos(phi), 1e-9);
  EXPECT_NEAR(ekf.state()(3), 50 + r * std::sin(phi), 1e-9);
  EXPECT_EQ(ekf.state()(1), 0.0);
  EXPECT_EQ(ekf.state()(5), 0.0);
  // Position covariance: sigma_r^2 along the line of sight, (r sigma_phi)^2 across it.
  const Eigen::Vector2d along(std::cos(phi), std::sin(phi)), across(-std::sin(phi), std::cos(phi));
  Eigen::Matrix2d Ppos;
  Ppos << ekf.covariance()(0, 0), ekf.covariance()(0, 3), ekf.covariance()(3, 0),
      ekf.covariance()(3, 3);
  EXPECT_NEAR(along.dot(Ppos * along), kR(0, 0), 1e-9);
  EXPECT_NEAR(across.dot(Ppos * across), r * r * kR(1, 1), 1e-6);
  EXPECT_NEAR(along.dot(Ppos * across), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(ekf.covariance()(1, 1), 64.0);
  EXPECT_DOUBLE_EQ(ekf.covariance()(5, 5), 2.25);
  EXPECT_TRUE(symmetricPositiveDefinite(ekf.covariance()));
}

TEST(Ekf, AcceptedUpdateShrinksPositionUncertainty) {
  Ekf ekf = settledFilter(EkfOptions{});
  ekf.predict();
  const double before = ekf.covariance()(0, 0) + ekf.covariance()(3, 3);
  EXPECT_EQ(ekf.update(exactMeasurement({0, 0}, {500, 0}), {500, 0}, kR), UpdateStatus::Accepted);
  EXPECT_LT(ekf.covariance()(0, 0) + ekf.covariance()(3, 3), before);
  EXPECT_TRUE(std::isfinite(ekf.lastNis()));
}

TEST(Ekf, NisIsNaNUntilTheFirstRealUpdate) {
  Ekf ekf(EkfOptions{});
  ekf.update({500, 0}, {0, 0}, kR);
  EXPECT_TRUE(std::isnan(ekf.lastNis()));
}

class NonFiniteInput : public ::testing::TestWithParam<int> {};

TEST_P(NonFiniteInput, IsRejectedAndLeavesTheTrackUntouched) {
  Ekf ekf = settledFilter(EkfOptions{});
  ekf.predict();
  const TargetVector x = ekf.state();
  const TargetMatrix P = ekf.covariance();
  Measurement z = exactMeasurement({0, 0}, {500, 0});
  Eigen::Vector2d uav(500, 0);
  Eigen::Matrix2d R = kR;
  switch (GetParam()) {
    case 0:
      z.range_m = kNaN;
      break;
    case 1:
      z.azimuth_rad = kInf;
      break;
    case 2:
      z.range_m = -kInf;
      break;
    case 3:
      uav.y() = kNaN;
      break;
    case 4:
      R(1, 1) = kNaN;
      break;
  }
  EXPECT_EQ(ekf.update(z, uav, R), UpdateStatus::RejectedNonFinite);
  EXPECT_EQ(ekf.state(), x);
  EXPECT_EQ(ekf.covariance(), P);
}

INSTANTIATE_TEST_SUITE_P(RangeAzimuthUavOrNoise, NonFiniteInput, ::testing::Range(0, 5));

TEST(Ekf, NonFiniteFirstMeasurementDoesNotInitialise) {
  Ekf ekf(EkfOptions{});
  EXPECT_EQ(ekf.update({kNaN, 0.1}, {0, 0}, kR), UpdateStatus::RejectedNonFinite);
  EXPECT_FALSE(ekf.initialised());
}

TEST(Ekf, GateRejectsObviousOutlierAndKeepsState) {
  EkfOptions o;
  o.gate_probability = 0.9999;
  Ekf ekf = settledFilter(o);
  ekf.predict();
  const TargetVector x = ekf.state();
  const TargetMatrix P = ekf.covariance();
  // 200 m off in range: ~40 sigma.
  EXPECT_EQ(ekf.update({700, kPi}, {500, 0}, kR), UpdateStatus::RejectedByGate);
  EXPECT_GT(ekf.lastNis(), ekf.gateThreshold());
  EXPECT_EQ(ekf.state(), x);
  EXPECT_EQ(ekf.covariance(), P);
}

TEST(Ekf, GateAcceptsOrdinaryMeasurement) {
  EkfOptions o;
  o.gate_probability = 0.9999;
  Ekf ekf = settledFilter(o);
  ekf.predict();
  EXPECT_EQ(ekf.update({505, kPi - 0.01}, {500, 0}, kR), UpdateStatus::Accepted);
}

TEST(Ekf, WithoutGateTheOutlierIsAbsorbed) {
  Ekf ekf = settledFilter(EkfOptions{});
  ekf.predict();
  EXPECT_EQ(ekf.update({700, kPi}, {500, 0}, kR), UpdateStatus::Accepted);
  EXPECT_LT(ekf.state()(0), -50.0);
}

TEST(Ekf, ResetForgetsTheTrack) {
  Ekf ekf = settledFilter(EkfOptions{});
  ekf.reset();
  EXPECT_FALSE(ekf.initialised());
  EXPECT_EQ(ekf.update({500, 0}, {0, 0}, kR), UpdateStatus::Initialised);
}

TEST(Ekf, CovarianceStaysSymmetricPositiveDefiniteOverHundredThousandSteps) {
  const EkfOptions o;
  Ekf ekf(o);
  Radar radar(RadarOptions{}, 2024);
  std::mt19937_64 rng(99);
  TargetVector x0 = TargetVector::Zero();
  x0(1) = 10.0;
  test::SingerTruth truth(o.Ts, o.alpha, o.sigma_a, x0);
  double theta = 0.0;
  for (int k = 0; k < 100000; ++k) {
    truth.step(rng);
    theta += 0.08 * o.Ts;
    const Eigen::Vector2d target = positionOf(truth.state());
    const Eigen::Vector2d uav = target + 500.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    ekf.predict();
    if (const auto z = radar.sample(target, uav)) ekf.update(*z, uav, radar.noiseCovariance());
    if (k % 1000 == 999) {
      ASSERT_TRUE(symmetricPositiveDefinite(ekf.covariance())) << "step " << k;
      ASSERT_LT((positionOf(ekf.state()) - target).norm(), 200.0) << "step " << k;
    }
  }
  EXPECT_TRUE(ekf.covariance().isApprox(ekf.covariance().transpose(), 0.0));
}

// A target driving north along x = 0, seen from a UAV at (500, 0): the azimuth runs through
// +-pi as the target crosses y = 0. The mirror image (UAV at (-500, 0), azimuth through 0)
// with the same noise must give exactly the mirrored estimate; a missing wrap would not.
TEST(Ekf, TargetCrossingThePlusMinusPiAzimuthLineIsTrackedSmoothly) {
  const EkfOptions o;
  Ekf east(o), west(o);
  const Eigen::Vector2d uav_east(500, 0), uav_west(-500, 0);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sigma_r = std::sqrt(kR(0, 0)), sigma_phi = std::sqrt(kR(1, 1));
  int sign_flips = 0;
  double last_azimuth = 0.0, worst_error = 0.0, worst_mirror_mismatch = 0.0;
  for (int k = 0; k <= 120; ++k) {
    const Eigen::Vector2d target(0.0, -300.0 + 5.0 * k * o.Ts);  // 10 m/s north
    const double nr = sigma_r * normal(rng), nphi = sigma_phi * normal(rng);
    const Measurement truth_east = exactMeasurement(target, uav_east);
    const Measurement z_east{truth_east.range_m + nr, wrapAngle(truth_east.azimuth_rad + nphi)};
    // Mirror x -> -x maps azimuth phi to pi - phi and the noise to -nphi.
    const Measurement z_west{z_east.range_m, wrapAngle(kPi - z_east.azimuth_rad)};
    if (k > 0 && z_east.azimuth_rad * last_azimuth < 0 && std::abs(z_east.azimuth_rad) > 2.0)
      ++sign_flips;
    last_azimuth = z_east.azimuth_rad;
    east.predict();
    west.predict();
    east.update(z_east, uav_east, kR);
    west.update(z_west, uav_west, kR);
    if (k >= 20) {
      worst_error = std::max(worst_error, (positionOf(east.state()) - target).norm());
      const Eigen::Vector2d mirrored(-west.state()(0), west.state()(3));
      worst_mirror_mismatch =
          std::max(worst_mirror_mismatch, (positionOf(east.state()) - mirrored).norm());
    }
  }
  EXPECT_GE(sign_flips, 1);  // the scenario really crosses the +-pi line
  EXPECT_LT(worst_error, 25.0);
  EXPECT_LT(worst_mirror_mismatch, 1e-6);
}

}  // namespace
}  // namespace standoff::tracking
