// Monte Carlo consistency of the road tracker: a car driven by the along-road Singer model of
// the tracker's cruise mode on a two-way road, at a lateral offset drawn from the tracker's own
// model once per run (uniform across the lane plus the map error), observed by the paper's two
// radars from ~500 m. The position NEES (dimension 2) of UAV 1's local track and of its fused track
// (with UAV 2's local track, through RoadTracker::fuse) must lie inside the 95 % interval of the
// run-average.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "tracking/consistency_statistics.h"
#include "tracking/orbiting_uavs.h"
#include "tracking/radar.h"
#include "tracking/road_drive_comparison.h"
#include "tracking/road_tracker.h"
#include "tracking/singer_model.h"

namespace standoff::tracking {
namespace {

constexpr int kRuns = 100;
constexpr int kSteps = 160;
// The track starts from one polar return with a zero-mean speed prior of 10 m/s on two lanes
// of opposite directions; that transient is the initialisation's, not the recursion's.
constexpr int kSkipSteps = 20;
#ifndef STANDOFF_ROAD_CONSISTENCY_SEED_BASE
#define STANDOFF_ROAD_CONSISTENCY_SEED_BASE 4000
#endif
// Fixed, so the test is deterministic; overridable at compile time to check other seeds.
constexpr unsigned kSeedBase = STANDOFF_ROAD_CONSISTENCY_SEED_BASE;

// The tracker keeps a small share of its off-road mode (whose cross-range variance is large) on
// the road, so it is slightly conservative: the NEES sits in the lower half of the band.
using test::averageChiSquareInterval;
using test::Interval;

using test::positionNees;

struct NeesResult {
  double local = 0, fused = 0;  // mean over kept steps of the run-average
  double local2 = 0;            // UAV 2's local track (the other radar)
  double fraction_local_inside = 0, fraction_fused_inside = 0;
};

NeesResult runMonteCarlo(double detection_probability) {
  const RoadTrackerOptions options;
  const auto map = test::straightMap();
  const Eigen::Matrix3d F = singerAxisTransition(options.off_road.Ts, options.along_alpha);
  // The truth switches between the cruise and manoeuvre models with the tracker's own
  // probabilities (it is never slow enough for the stopped one), as an IMM's consistency test
  // requires: against a truth that never manoeuvres the IMM would be conservative by design.
  const Eigen::Matrix3d L[2] = {
      Eigen::LLT<Eigen::Matrix3d>(
          singerAxisProcessNoise(options.off_road.Ts, options.along_alpha, options.cruise_sigma_a))
          .matrixL(),
      Eigen::LLT<Eigen::Matrix3d>(singerAxisProcessNoise(options.off_road.Ts, options.along_alpha,
                                                         options.manoeuvre_sigma_a))
          .matrixL()};
  std::vector<double> local(kSteps, 0.0), fused(kSteps, 0.0), local2(kSteps, 0.0);
  for (int run = 0; run < kRuns; ++run) {
    std::mt19937_64 rng(kSeedBase + run);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> across(-1.6, 1.6);
    const double offset = across(rng) + options.map_sigma_m * normal(rng);
    Eigen::Vector3d truth(100.0, 14.0 + normal(rng), 0.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int mode = 0;
    RadarOptions o1 = test::paperRadar(0), o2 = test::paperRadar(1);
    o1.detection_probability = o2.detection_probability = detection_probability;
    Radar radar1(o1, kSeedBase + 2000 + 2 * run), radar2(o2, kSeedBase + 2001 + 2 * run);
    RoadTracker uav1_tracker(map, options, 1), uav2_tracker(map, options, 1);
    const double theta0 = 2.0 * M_PI * run / kRuns;
    for (int k = 0; k < kSteps; ++k) {
      if (k > 0) {
        const double p_switch =
            mode == 0 ? options.p_cruise_to_manoeuvre : options.p_manoeuvre_to_cruise;
        if (uniform(rng) < p_switch) mode = 1 - mode;
        truth = F * truth + L[mode] * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
      }
      const Eigen::Vector2d target(truth(0), -offset);  // "east" at y = 0, left is +y
      const auto [uav1, uav2] = test::orbitingUavs(target, theta0, options.off_road.Ts, k);
      uav1_tracker.step(radar1.sample(target, uav1), uav1, radar1.noiseCovariance());
      uav2_tracker.step(radar2.sample(target, uav2), uav2, radar2.noiseCovariance());
      if (!uav1_tracker.hasTrack() || !uav2_tracker.hasTrack()) continue;
      uav1_tracker.clearPartners();
      uav1_tracker.addPartner(uav2_tracker.localTrack(), 0);
      Track f;
      uav1_tracker.fuse(f);
      local[k] += positionNees(uav1_tracker.localTrack(), target) / kRuns;
      local2[k] += positionNees(uav2_tracker.localTrack(), target) / kRuns;
      fused[k] += positionNees(f, target) / kRuns;
    }
  }
  const Interval band = averageChiSquareInterval(2, kRuns);
  NeesResult r;
  for (int k = kSkipSteps; k < kSteps; ++k) {
    r.local += local[k] / (kSteps - kSkipSteps);
    r.local2 += local2[k] / (kSteps - kSkipSteps);
    r.fused += fused[k] / (kSteps - kSkipSteps);
    r.fraction_local_inside += band.contains(local[k]) ? 1.0 / (kSteps - kSkipSteps) : 0.0;
    r.fraction_fused_inside += band.contains(fused[k]) ? 1.0 / (kSteps - kSkipSteps) : 0.0;
  }
  return r;
}

void expectConsistent(const NeesResult& r) {
  const Interval band = averageChiSquareInterval(2, kRuns);
  ::testing::Test::RecordProperty("mean_nees_local", std::to_string(r.local));
  ::testing::Test::RecordProperty("mean_nees_fused", std::to_string(r.fused));
  std::printf(
      "    position NEES local %.2f fused %.2f, band [%.2f, %.2f], steps inside %.0f %% / %.0f "
      "%%\n",
      r.local, r.fused, band.lo, band.hi, 100 * r.fraction_local_inside,
      100 * r.fraction_fused_inside);
  ::testing::Test::RecordProperty("mean_nees_local_radar2", std::to_string(r.local2));
  std::printf("    position NEES local with the other radar %.2f\n", r.local2);
  EXPECT_TRUE(band.contains(r.local2))
      << r.local2 << " not in [" << band.lo << ", " << band.hi << "]";
  EXPECT_TRUE(band.contains(r.local))
      << r.local << " not in [" << band.lo << ", " << band.hi << "]";
  EXPECT_TRUE(band.contains(r.fused))
      << r.fused << " not in [" << band.lo << ", " << band.hi << "]";
  // Each step's run-average is itself a 95 % test, and the steps of one run are correlated
  // (the lateral offset is drawn once per run). The local track sits in the band's lower half
  // (see above), so more of its steps fall just below it. Checked on seed bases 4000, 11000,
  // 23000 and 37000: local 66-89 %, fused 79-96 % of the steps inside.
  EXPECT_GT(r.fraction_local_inside, 0.5);
  EXPECT_GT(r.fraction_fused_inside, 0.7);
}

TEST(RoadTrackerConsistency, LocalAndFusedPositionNeesLieInTheirBand) {
  expectConsistent(runMonteCarlo(1.0));
}

TEST(RoadTrackerConsistency, StaysConsistentWithMissedReturns) {
  expectConsistent(runMonteCarlo(0.7));
}

}  // namespace
}  // namespace standoff::tracking
