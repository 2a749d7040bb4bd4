// Monte Carlo consistency of the EKF and of the two-UAV fused track, on a target simulated
// from the Singer model itself and observed by the paper's two radars from ~500 m; with every
// return, and with missed detections (the filter coasts on its prediction when a look returns
// nothing, and fusion uses the tracks as they are).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "tracking/consistency_statistics.h"
#include "tracking/ekf.h"
#include "tracking/orbiting_uavs.h"
#include "tracking/radar.h"
#include "tracking/singer_truth.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {
namespace {

constexpr int kRuns = 100;
constexpr int kSteps = 300;
#ifndef STANDOFF_CONSISTENCY_SEED_BASE
#define STANDOFF_CONSISTENCY_SEED_BASE 1000
#endif
// Fixed, so the test is deterministic; overridable at compile time to check other seeds.
constexpr unsigned kSeedBase = STANDOFF_CONSISTENCY_SEED_BASE;
// The first steps are skipped: the track starts from one polar return with a zero-mean,
// deliberately broad velocity/acceleration prior (acceleration sigma 2 vs the Singer 0.66), so
// the filter is conservative until the prior has washed out. That transient is a property of
// the initialisation, not of the recursion whose consistency is under test.
constexpr int kSkipSteps = 10;

using test::averageChiSquareInterval;
using test::Interval;
using test::nees;

struct MonteCarloResult {
  std::vector<double> mean_nees1, mean_nees2;   // per step, averaged over runs
  std::vector<double> mean_nis1;                // per step, averaged over runs
  double rmse1 = 0, rmse2 = 0, rmse_fused = 0;  // position RMSE over runs and kept steps
  double fused_position_nees = 0;               // mean 2-D position NEES of the fused track
  double measured_frac = 0;                     // share of the looks that returned the car
};

MonteCarloResult runMonteCarlo(double detection_probability) {
  const EkfOptions options;     // paper Table 1: Ts 0.5, alpha 0.6, sigma_a 0.66
  RadarOptions radar1_options;  // 5 m, 3.5 deg
  RadarOptions radar2_options;
  radar2_options.sigma_r_m = 7.5;
  radar2_options.sigma_phi_deg = 2.0;
  radar1_options.detection_probability = radar2_options.detection_probability =
      detection_probability;

  MonteCarloResult result;
  result.mean_nees1.assign(kSteps, 0.0);
  result.mean_nees2.assign(kSteps, 0.0);
  result.mean_nis1.assign(kSteps, 0.0);
  double se1 = 0, se2 = 0, se_fused = 0, fused_nees = 0;
  int samples = 0, nis_samples = 0;
  long looks = 0, returns = 0;

  for (int run = 0; run < kRuns; ++run) {
    std::mt19937_64 rng(kSeedBase + run);
    std::normal_distribution<double> normal(0.0, 1.0);
    // Truth drawn from the filter's own prior so that the initial state is consistent too.
    TargetVector x0 = TargetVector::Zero();
    x0(1) = options.init_velocity_sigma_mps * normal(rng);
    x0(4) = options.init_velocity_sigma_mps * normal(rng);
    x0(2) = options.sigma_a * normal(rng);
    x0(5) = options.sigma_a * normal(rng);
    test::SingerTruth truth(options.Ts, options.alpha, options.sigma_a, x0);
    Radar radar1(radar1_options, kSeedBase + 2 * run + 1),
        radar2(radar2_options, kSeedBase + 2 * run + 2);
    Ekf ekf1(options), ekf2(options);
    const double theta0 = 2.0 * 3.141592653589793 * run / kRuns;

    for (int k = 0; k < kSteps; ++k) {
      if (k > 0) truth.step(rng);
      const Eigen::Vector2d target = positionOf(truth.state());
      const auto [uav1, uav2] = test::orbitingUavs(target, theta0, options.Ts, k);
      ekf1.predict();
      ekf2.predict();
      // A look that returns nothing leaves the prediction as the track (coasting).
      const auto z1 = radar1.sample(target, uav1);
      const auto z2 = radar2.sample(target, uav2);
      if (z1) ekf1.update(*z1, uav1, radar1.noiseCovariance());
      if (z2) ekf2.update(*z2, uav2, radar2.noiseCovariance());
      if (k < kSkipSteps) continue;
      // Both tracks start from a return: at 60 % detections a start can be a few steps late.
      if (!ekf1.initialised() || !ekf2.initialised()) continue;
      looks += 2;
      returns += (z1 ? 1 : 0) + (z2 ? 1 : 0);
      const Track fused = fuseTwoTracks(ekf1.track(), ekf2.track());
      result.mean_nees1[k] += nees(ekf1.track(), truth.state()) / kRuns;
      result.mean_nees2[k] += nees(ekf2.track(), truth.state()) / kRuns;
      if (z1) {
        result.mean_nis1[k] += ekf1.lastNis();
        ++nis_samples;
      }
      const Eigen::Vector2d fused_error = positionOf(fused.x) - target;
      Eigen::Matrix2d fused_position_cov;
      fused_position_cov << fused.P(kPosX, kPosX), fused.P(kPosX, kPosY), fused.P(kPosY, kPosX),
          fused.P(kPosY, kPosY);
      fused_nees += fused_error.dot(fused_position_cov.llt().solve(fused_error));
      se1 += (positionOf(ekf1.state()) - target).squaredNorm();
      se2 += (positionOf(ekf2.state()) - target).squaredNorm();
      se_fused += (positionOf(fused.x) - target).squaredNorm();
      ++samples;
    }
  }
  result.rmse1 = std::sqrt(se1 / samples);
  result.rmse2 = std::sqrt(se2 / samples);
  result.rmse_fused = std::sqrt(se_fused / samples);
  result.fused_position_nees = fused_nees / samples;
  result.measured_frac = double(returns) / looks;
  // The NIS exists only at the steps that measured: average it over those.
  const double nis_scale = double(kRuns) * (kSteps - kSkipSteps) / std::max(nis_samples, 1);
  for (double& v : result.mean_nis1) v *= nis_scale / kRuns;
  return result;
}

const MonteCarloResult& monteCarlo() {
  static const MonteCarloResult result = runMonteCarlo(1.0);  // ~60k updates, computed once
  return result;
}

// 60 % of the looks return the car (the missed-detection case).
const MonteCarloResult& coasting() {
  static const MonteCarloResult result = runMonteCarlo(0.6);
  return result;
}

double meanOverKeptSteps(const std::vector<double>& v) {
  double sum = 0;
  for (int k = kSkipSteps; k < kSteps; ++k) sum += v[k];
  return sum / (kSteps - kSkipSteps);
}

double fractionInside(const std::vector<double>& v, const Interval& interval) {
  int inside = 0;
  for (int k = kSkipSteps; k < kSteps; ++k) inside += interval.contains(v[k]) ? 1 : 0;
  return double(inside) / (kSteps - kSkipSteps);
}

TEST(EkfConsistency, AverageNeesOfEachRadarLiesInItsChiSquareInterval) {
  const Interval interval = averageChiSquareInterval(6, kRuns);
  const double nees1 = meanOverKeptSteps(monteCarlo().mean_nees1);
  const double nees2 = meanOverKeptSteps(monteCarlo().mean_nees2);
  RecordProperty("mean_nees_radar1", std::to_string(nees1));
  RecordProperty("mean_nees_radar2", std::to_string(nees2));
  EXPECT_TRUE(interval.contains(nees1))
      << nees1 << " not in [" << interval.lo << ", " << interval.hi << "]";
  EXPECT_TRUE(interval.contains(nees2))
      << nees2 << " not in [" << interval.lo << ", " << interval.hi << "]";
}

TEST(EkfConsistency, AlmostEveryStepsRunAverageNeesLiesInTheInterval) {
  // Each step's run-average is itself a 95 % test; allow for the 5 % that miss plus slack.
  const Interval interval = averageChiSquareInterval(6, kRuns);
  const double inside1 = fractionInside(monteCarlo().mean_nees1, interval);
  const double inside2 = fractionInside(monteCarlo().mean_nees2, interval);
  RecordProperty("fraction_inside_radar1", std::to_string(inside1));
  RecordProperty("fraction_inside_radar2", std::to_string(inside2));
  EXPECT_GT(inside1, 0.88);
  EXPECT_GT(inside2, 0.88);
}

TEST(EkfConsistency, AverageNisLiesInItsChiSquareInterval) {
  const Interval interval = averageChiSquareInterval(2, kRuns);
  const double nis = meanOverKeptSteps(monteCarlo().mean_nis1);
  RecordProperty("mean_nis_radar1", std::to_string(nis));
  EXPECT_TRUE(interval.contains(nis))
      << nis << " not in [" << interval.lo << ", " << interval.hi << "]";
}

TEST(EkfConsistency, FusedPositionRmseIsBelowEachSingleRadar) {
  const MonteCarloResult& r = monteCarlo();
  RecordProperty("rmse_radar1_m", std::to_string(r.rmse1));
  RecordProperty("rmse_radar2_m", std::to_string(r.rmse2));
  RecordProperty("rmse_fused_m", std::to_string(r.rmse_fused));
  EXPECT_LT(r.rmse_fused, r.rmse1);
  EXPECT_LT(r.rmse_fused, r.rmse2);
}

TEST(EkfConsistency, CoastingThroughMissedDetectionsStaysConsistent) {
  // With 60 % detections each filter predicts through the misses; its covariance grows with
  // the Singer process noise exactly as its error does, so the NEES stays in the interval.
  const MonteCarloResult& r = coasting();
  EXPECT_NEAR(r.measured_frac, 0.6, 0.01);
  const Interval interval = averageChiSquareInterval(6, kRuns);
  const double nees1 = meanOverKeptSteps(r.mean_nees1);
  const double nees2 = meanOverKeptSteps(r.mean_nees2);
  RecordProperty("coasting_mean_nees_radar1", std::to_string(nees1));
  RecordProperty("coasting_mean_nees_radar2", std::to_string(nees2));
  EXPECT_TRUE(interval.contains(nees1))
      << nees1 << " not in [" << interval.lo << ", " << interval.hi << "]";
  EXPECT_TRUE(interval.contains(nees2))
      << nees2 << " not in [" << interval.lo << ", " << interval.hi << "]";
  EXPECT_GT(fractionInside(r.mean_nees1, interval), 0.88);
}

TEST(EkfConsistency, FusedTrackWithMissedDetectionsIsConsistentAndLosesLittle) {
  const MonteCarloResult& full = monteCarlo();
  const MonteCarloResult& r = coasting();
  RecordProperty("fused_position_nees_full", std::to_string(full.fused_position_nees));
  RecordProperty("fused_position_nees_coasting", std::to_string(r.fused_position_nees));
  RecordProperty("rmse_fused_full_m", std::to_string(full.rmse_fused));
  RecordProperty("rmse_fused_coasting_m", std::to_string(r.rmse_fused));
  // Two-track fusion ignores the tracks' common process noise, so it is mildly overconfident
  // (measured 2.39 with every return, 2.41 with 60 %, against 2 for a consistent track); the
  // misses must not make that worse: the coasting tracks' grown covariances are fused as they
  // are.
  EXPECT_GT(full.fused_position_nees, 1.5);
  EXPECT_LT(full.fused_position_nees, 3.0);
  EXPECT_GT(r.fused_position_nees, 1.5);
  EXPECT_LT(r.fused_position_nees, 3.0);
  EXPECT_LT(r.fused_position_nees, 1.1 * full.fused_position_nees);
  // The fused track's RMSE with 60 % detections stays within 1.6x the full-detection one
  // (measured 6.30 vs 4.81 m: 1.31x).
  EXPECT_LT(r.rmse_fused, 1.6 * full.rmse_fused) << r.rmse_fused << " vs " << full.rmse_fused;
  EXPECT_LT(r.rmse_fused, r.rmse1);
}

}  // namespace
}  // namespace standoff::tracking
