#include "tracking/radar.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/test_data.h"
#include "tracking/angles.h"

namespace standoff::tracking {
namespace {

nlohmann::json radarVector() {
  return test::loadJson("vectors/radar_fusion_vectors.json")["radar"];
}

TargetVector vectorTarget() { return test::toVector(radarVector()["target_state"]); }
Eigen::Vector2d vectorUav() { return test::toVector(radarVector()["uav_pos"]); }

TEST(RadarModel, PredictionMatchesVector) {
  const Eigen::Vector2d h = radarPrediction(vectorTarget(), vectorUav());
  const Eigen::Vector2d expected = test::toVector(radarVector()["h"]);
  EXPECT_NEAR(h(0), expected(0), 1e-9 * expected(0));
  EXPECT_NEAR(h(1), expected(1), 1e-9 * std::abs(expected(1)));
}

TEST(RadarModel, JacobianMatchesVector) {
  const Eigen::MatrixXd H = radarJacobian(vectorTarget(), vectorUav());
  const Eigen::MatrixXd expected = test::toMatrix(radarVector()["H"]);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(H(i, j), expected(i, j), 1e-9 * std::abs(expected(i, j))) << i << "," << j;
}

TEST(RadarModel, JacobianMatchesCentralDifferences) {
  const Eigen::Vector2d uav(1500.0, 200.0);
  // All four quadrants, including dx = 0 where the paper's eq 22 would divide by zero.
  for (const Eigen::Vector2d& offset :
       {Eigen::Vector2d(-300, -500), Eigen::Vector2d(400, 30), Eigen::Vector2d(-20, 450),
        Eigen::Vector2d(0.0, -600), Eigen::Vector2d(350, -350)}) {
    TargetVector x;
    x << uav.x() + offset.x(), 3, 0.2, uav.y() + offset.y(), -4, 0.1;
    const Eigen::Matrix<double, 2, 6> H = radarJacobian(x, uav);
    const double step = 1e-3;
    for (int j = 0; j < 6; ++j) {
      TargetVector plus = x, minus = x;
      plus(j) += step;
      minus(j) -= step;
      Eigen::Vector2d diff = radarPrediction(plus, uav) - radarPrediction(minus, uav);
      diff(1) = wrapAngle(diff(1));
      const Eigen::Vector2d numeric = diff / (2 * step);
      EXPECT_NEAR(H(0, j), numeric(0), 1e-8) << "j=" << j;
      EXPECT_NEAR(H(1, j), numeric(1), 1e-10) << "j=" << j;
    }
  }
}

TEST(RadarModel, NoiseCovarianceOfBothPaperRadarsMatchesVector) {
  RadarOptions uav1;  // defaults are the paper's UAV1: 5 m, 3.5 deg
  RadarOptions uav2;
  uav2.sigma_r_m = 7.5;
  uav2.sigma_phi_deg = 2.0;
  const Eigen::MatrixXd R1 = test::toMatrix(radarVector()["R_uav1"]);
  const Eigen::MatrixXd R2 = test::toMatrix(radarVector()["R_uav2"]);
  EXPECT_TRUE(radarNoiseCovariance(uav1).isApprox(R1, 1e-12));
  EXPECT_TRUE(radarNoiseCovariance(uav2).isApprox(R2, 1e-12));
  EXPECT_TRUE(Radar(uav2, 1).noiseCovariance().isApprox(R2, 1e-12));
}

TEST(RadarModel, InnovationWrapsAzimuthAsInVector) {
  const auto ex = radarVector()["wrap_example"];
  const Measurement z{ex["z"][0], ex["z"][1]};
  const Eigen::Vector2d nu = radarInnovation(z, test::toVector(ex["h_pred"]));
  const Eigen::Vector2d expected = test::toVector(ex["wrapped_innovation"]);
  EXPECT_NEAR(nu(0), expected(0), 1e-9);
  EXPECT_NEAR(nu(1), expected(1), 1e-12);
}

TEST(RadarOptions, DefaultsAreValid) { EXPECT_EQ(RadarOptions{}.validate(), ""); }

TEST(RadarOptions, ValidateNamesTheBadField) {
  RadarOptions o;
  o.sigma_phi_deg = -1;
  EXPECT_NE(o.validate().find("sigma_phi_deg"), std::string::npos);
  o = RadarOptions{};
  o.detection_probability = 1.5;
  EXPECT_NE(o.validate().find("detection_probability"), std::string::npos);
  o = RadarOptions{};
  o.max_range_m = 0;
  EXPECT_NE(o.validate().find("max_range_m"), std::string::npos);
  EXPECT_THROW(Radar(o, 1), std::invalid_argument);
}

TEST(RadarSampling, SameSeedGivesSameSamples) {
  Radar a(RadarOptions{}, 42), b(RadarOptions{}, 42);
  const Eigen::Vector2d target(100, 200), uav(600, 200);
  for (int i = 0; i < 100; ++i) {
    const auto za = a.sample(target, uav);
    const auto zb = b.sample(target, uav);
    ASSERT_TRUE(za && zb);
    EXPECT_EQ(za->range_m, zb->range_m);
    EXPECT_EQ(za->azimuth_rad, zb->azimuth_rad);
  }
}

TEST(RadarSampling, DifferentSeedsGiveDifferentSamples) {
  Radar a(RadarOptions{}, 1), b(RadarOptions{}, 2);
  const Eigen::Vector2d target(0, 0), uav(500, 0);
  EXPECT_NE(a.sample(target, uav)->range_m, b.sample(target, uav)->range_m);
}

TEST(RadarSampling, NoiseHasConfiguredMeanAndSpread) {
  RadarOptions o;
  o.sigma_r_m = 7.5;
  o.sigma_phi_deg = 2.0;
  Radar radar(o, 7);
  const Eigen::Vector2d target(0, 0), uav(0, -500);  // true azimuth +pi/2, range 500
  const int n = 20000;
  double sum_r = 0, sum_r2 = 0, sum_p = 0, sum_p2 = 0;
  for (int i = 0; i < n; ++i) {
    const Measurement z = *radar.sample(target, uav);
    const double dr = z.range_m - 500.0, dp = wrapAngle(z.azimuth_rad - kPi / 2);
    sum_r += dr, sum_r2 += dr * dr, sum_p += dp, sum_p2 += dp * dp;
  }
  // Seeded, so deterministic; bounds are ~5 standard errors.
  EXPECT_NEAR(sum_r / n, 0.0, 5 * 7.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_r2 / n), 7.5, 0.04 * 7.5);
  EXPECT_NEAR(sum_p / n, 0.0, 5 * degToRad(2.0) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_p2 / n), degToRad(2.0), 0.04 * degToRad(2.0));
}

TEST(RadarSampling, AzimuthSamplesStayWrappedNearPlusMinusPi) {
  Radar radar(RadarOptions{}, 3);
  const Eigen::Vector2d target(0, 0), uav(500, 0);  // true azimuth exactly pi
  for (int i = 0; i < 1000; ++i) {
    const double az = radar.sample(target, uav)->azimuth_rad;
    EXPECT_GT(az, -kPi);
    EXPECT_LE(az, kPi);
  }
}

TEST(RadarSampling, TargetBeyondMaximumRangeGivesNoMeasurement) {
  RadarOptions o;
  o.max_range_m = 1000;
  Radar radar(o, 5);
  EXPECT_FALSE(radar.sample({0, 0}, {1000.5, 0}).has_value());
  EXPECT_TRUE(radar.sample({0, 0}, {999.5, 0}).has_value());
}

TEST(RadarSampling, DetectionProbabilityGivesMatchingFractionOfMisses) {
  RadarOptions o;
  o.detection_probability = 0.7;
  Radar radar(o, 11);
  int detected = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) detected += radar.sample({0, 0}, {500, 0}).has_value() ? 1 : 0;
  EXPECT_NEAR(detected / double(n), 0.7, 5 * std::sqrt(0.7 * 0.3 / n));
}

TEST(RadarSampling, ZeroDetectionProbabilityNeverDetects) {
  RadarOptions o;
  o.detection_probability = 0.0;
  Radar radar(o, 11);
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(radar.sample({0, 0}, {500, 0}).has_value());
}

TEST(RadarSampling, MissedDetectionsDoNotShiftTheNoiseStream) {
  // Same seed, one radar with misses: whenever both detect, the samples are identical.
  RadarOptions lossy;
  lossy.detection_probability = 0.5;
  Radar always(RadarOptions{}, 9), sometimes(lossy, 9);
  int compared = 0;
  for (int i = 0; i < 200; ++i) {
    const auto a = always.sample({0, 0}, {400, 300});
    const auto b = sometimes.sample({0, 0}, {400, 300});
    if (!b) continue;
    ++compared;
    EXPECT_EQ(a->range_m, b->range_m);
  }
  EXPECT_GT(compared, 50);
}

}  // namespace
}  // namespace standoff::tracking
