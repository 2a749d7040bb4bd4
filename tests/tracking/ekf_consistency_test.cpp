// Monte Carlo consistency of the EKF and of the two-UAV fused track, on a target simulated
// from the Singer model itself and observed by the paper's two radars from ~500 m.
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
};

MonteCarloResult runMonteCarlo() {
  const EkfOptions options;     // paper Table 1: Ts 0.5, alpha 0.6, sigma_a 0.66
  RadarOptions radar1_options;  // 5 m, 3.5 deg
  RadarOptions radar2_options;
  radar2_options.sigma_r_m = 7.5;
  radar2_options.sigma_phi_deg = 2.0;

  MonteCarloResult result;
  result.mean_nees1.assign(kSteps, 0.0);
  result.mean_nees2.assign(kSteps, 0.0);
  result.mean_nis1.assign(kSteps, 0.0);
  double se1 = 0, se2 = 0, se_fused = 0;
  int samples = 0;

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
      ekf1.update(*radar1.sample(target, uav1), uav1, radar1.noiseCovariance());
      ekf2.update(*radar2.sample(target, uav2), uav2, radar2.noiseCovariance());
      if (k < kSkipSteps) continue;
      const Track fused = fuseTwoTracks(ekf1.track(), ekf2.track());
      result.mean_nees1[k] += nees(ekf1.track(), truth.state()) / kRuns;
      result.mean_nees2[k] += nees(ekf2.track(), truth.state()) / kRuns;
      result.mean_nis1[k] += ekf1.lastNis() / kRuns;
      se1 += (positionOf(ekf1.state()) - target).squaredNorm();
      se2 += (positionOf(ekf2.state()) - target).squaredNorm();
      se_fused += (positionOf(fused.x) - target).squaredNorm();
      ++samples;
    }
  }
  result.rmse1 = std::sqrt(se1 / samples);
  result.rmse2 = std::sqrt(se2 / samples);
  result.rmse_fused = std::sqrt(se_fused / samples);
  return result;
}

const MonteCarloResult& monteCarlo() {
  static const MonteCarloResult result = runMonteCarlo();  // ~60k updates, computed once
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

}  // namespace
}  // namespace standoff::tracking
