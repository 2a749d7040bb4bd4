// Monte Carlo consistency of the fused track of a team of n = 3 and 4 UAVs. Each UAV fuses its
// own local EKF track with the local tracks of all its partners every step. The local tracks
// share the target's process noise, so they are correlated: repeated two-track fusion (which
// assumes independence) double-counts and becomes over-confident, while sequential covariance
// intersection stays consistent for any correlation. The test asserts CI's average NEES does
// not exceed the upper end of the 95 % chi-square interval and that it still beats each radar.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tracking/consistency_statistics.h"
#include "tracking/ekf.h"
#include "tracking/radar.h"
#include "tracking/singer_truth.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {
namespace {

using test::averageChiSquareInterval;
using test::nees;

constexpr int kRuns = 60;
constexpr int kSteps = 200;
constexpr int kSkipSteps = 10;  // the initial prior washes out (see ekf_consistency_test.cpp)

struct TeamResult {
  double mean_nees_ci = 0;     // fused by covariance intersection, average over runs and steps
  double mean_nees_naive = 0;  // fused by repeated two-track fusion
  double rmse_ci = 0, rmse_naive = 0;
  double rmse_best_single = 1e30;  // the best radar's own EKF
};

TeamResult runTeam(int n) {
  const EkfOptions options;
  // The paper's two radars, alternating, so every team mixes range- and azimuth-good sensors.
  std::vector<RadarOptions> radars(n);
  for (int i = 0; i < n; ++i) {
    radars[i].sigma_r_m = i % 2 == 0 ? 5.0 : 7.5;
    radars[i].sigma_phi_deg = i % 2 == 0 ? 3.5 : 2.0;
  }
  TeamResult r;
  std::vector<double> se_single(n, 0.0);
  double se_ci = 0, se_naive = 0;
  int samples = 0;
  for (int run = 0; run < kRuns; ++run) {
    std::mt19937_64 rng(5000 + 97 * n + run);
    std::normal_distribution<double> normal(0.0, 1.0);
    TargetVector x0 = TargetVector::Zero();
    x0(1) = options.init_velocity_sigma_mps * normal(rng);
    x0(4) = options.init_velocity_sigma_mps * normal(rng);
    test::SingerTruth truth(options.Ts, options.alpha, options.sigma_a, x0);
    std::vector<Radar> radar;
    std::vector<Ekf> ekf;
    for (int i = 0; i < n; ++i) {
      radar.emplace_back(radars[i], 7000 + 31 * run + i);
      ekf.emplace_back(options);
    }
    for (int k = 0; k < kSteps; ++k) {
      if (k > 0) truth.step(rng);
      const Eigen::Vector2d target = positionOf(truth.state());
      const double theta = 0.08 * options.Ts * k + run;
      for (int i = 0; i < n; ++i) {
        const double phase = theta + 2.0 * M_PI * i / n;
        const Eigen::Vector2d uav =
            target + 500.0 * Eigen::Vector2d(std::cos(phase), std::sin(phase));
        ekf[i].predict();
        ekf[i].update(*radar[i].sample(target, uav), uav, radar[i].noiseCovariance());
      }
      if (k < kSkipSteps) continue;
      // UAV 0's view: its own track and its partners' local tracks.
      std::vector<Track> partners;
      for (int i = 1; i < n; ++i) partners.push_back(ekf[i].track());
      const Track ci = fuseTracks(ekf[0].track(), partners);
      Track naive = ekf[0].track();
      for (const Track& p : partners) naive = fuseTwoTracks(naive, p);
      r.mean_nees_ci += nees(ci, truth.state());
      r.mean_nees_naive += nees(naive, truth.state());
      se_ci += (positionOf(ci.x) - target).squaredNorm();
      se_naive += (positionOf(naive.x) - target).squaredNorm();
      for (int i = 0; i < n; ++i)
        se_single[i] += (positionOf(ekf[i].state()) - target).squaredNorm();
      ++samples;
    }
  }
  r.mean_nees_ci /= samples;
  r.mean_nees_naive /= samples;
  r.rmse_ci = std::sqrt(se_ci / samples);
  r.rmse_naive = std::sqrt(se_naive / samples);
  for (double se : se_single)
    r.rmse_best_single = std::min(r.rmse_best_single, std::sqrt(se / samples));
  return r;
}

class TeamFusionConsistency : public ::testing::TestWithParam<int> {};

TEST_P(TeamFusionConsistency, CovarianceIntersectionStaysConsistentAndBeatsEachRadar) {
  const int n = GetParam();
  const TeamResult r = runTeam(n);
  // Every kept step of every run is one chi-square(6) sample if the fused P is honest; CI is
  // conservative by construction, so only the upper end is a requirement.
  const int samples = kRuns * (kSteps - kSkipSteps);
  const double upper = averageChiSquareInterval(6, samples).hi;
  RecordProperty("mean_nees_ci", std::to_string(r.mean_nees_ci));
  RecordProperty("mean_nees_naive", std::to_string(r.mean_nees_naive));
  RecordProperty("rmse_ci_m", std::to_string(r.rmse_ci));
  RecordProperty("rmse_naive_m", std::to_string(r.rmse_naive));
  RecordProperty("rmse_best_single_m", std::to_string(r.rmse_best_single));
  EXPECT_LE(r.mean_nees_ci, upper) << "n = " << n;
  EXPECT_LT(r.rmse_ci, r.rmse_best_single) << "n = " << n;
}

TEST_P(TeamFusionConsistency, RepeatedTwoTrackFusionIsOverConfident) {
  // Why the team does not chain the two-track formula: it counts the common process noise once
  // per partner, and its NEES leaves the consistent interval from above.
  const int n = GetParam();
  const TeamResult r = runTeam(n);
  const int samples = kRuns * (kSteps - kSkipSteps);
  EXPECT_GT(r.mean_nees_naive, averageChiSquareInterval(6, samples).hi) << "n = " << n;
}

INSTANTIATE_TEST_SUITE_P(ThreeAndFourUavs, TeamFusionConsistency, ::testing::Values(3, 4));

}  // namespace
}  // namespace standoff::tracking
