#pragma once
// Runs the road tracker and the Singer EkfTracker side by side on the same radar returns of a
// synthetic drive: two UAVs orbiting the car at 500 m, 90 degrees apart, with the paper's two
// radars; each UAV fuses its local track with the other's. Errors of UAV 1's local and fused
// tracks and of its 8 s prediction, split into on-road and off-road steps.
#include <cmath>
#include <memory>
#include <random>

#include <Eigen/Core>

#include "tracking/ekf_tracker.h"
#include "tracking/orbiting_uavs.h"
#include "tracking/radar.h"
#include "tracking/road_scenarios.h"
#include "tracking/road_tracker.h"

namespace standoff::tracking::test {

struct ErrorSum {
  double se = 0;
  int n = 0;
  void add(double e2) { se += e2, ++n; }
  double rmse() const { return n > 0 ? std::sqrt(se / n) : 0.0; }
};

struct DriveErrors {
  ErrorSum local, fused, predicted, off_road;
};

struct DriveComparison {
  DriveErrors road, singer;
  double max_off_road_error_road = 0;
};

inline constexpr int kWarmUpSteps = 20;
inline constexpr int kPredictionSteps = 16;  // 8 s at Ts = 0.5

inline RadarOptions paperRadar(int i) {
  RadarOptions r;
  r.sigma_r_m = i == 0 ? 5.0 : 7.5;
  r.sigma_phi_deg = i == 0 ? 3.5 : 2.0;
  return r;
}

inline void record(TargetTracker& self, TargetTracker& partner, const PathDrive& drive, int k,
                   DriveErrors& errors, double* max_off = nullptr) {
  if (!self.hasTrack() || !partner.hasTrack()) return;
  self.clearPartners();
  self.addPartner(partner.localTrack(), 0);
  Track fused;
  self.fuse(fused);
  if (k < kWarmUpSteps) return;
  const Eigen::Vector2d truth = drive.truth[k];
  const double e_fused = (positionOf(fused.x) - truth).squaredNorm();
  if (!drive.on_road[k]) {
    errors.off_road.add(e_fused);
    if (max_off) *max_off = std::max(*max_off, std::sqrt(e_fused));
    return;
  }
  errors.local.add((positionOf(self.localTrack().x) - truth).squaredNorm());
  errors.fused.add(e_fused);
  if (k + kPredictionSteps < static_cast<int>(drive.truth.size())) {
    Eigen::Matrix2Xd positions(2, kPredictionSteps + 1);
    self.predictPositions(fused.x, positions);
    errors.predicted.add(
        (positions.col(kPredictionSteps) - drive.truth[k + kPredictionSteps]).squaredNorm());
  }
}

// runs drives with different noise and lateral offsets; detection_probability < 1 drops returns;
// signals, when given, are the road trackers' traffic lights.
inline DriveComparison compareOnDrive(const std::shared_ptr<const RoadMap>& map, PathDrive& drive,
                                      int steps, int runs, double detection_probability = 1.0,
                                      const RoadTrackerOptions& options = {},
                                      std::shared_ptr<const RoadSignals> signals = nullptr) {
  DriveComparison result;
  for (int run = 0; run < runs; ++run) {
    std::mt19937_64 rng(900 + run);
    std::uniform_real_distribution<double> offset(-1.6, 1.6);
    drive.sample(options.off_road.Ts, steps, offset(rng));
    RadarOptions o1 = paperRadar(0), o2 = paperRadar(1);
    o1.detection_probability = o2.detection_probability = detection_probability;
    Radar radar1(o1, 100 + 2 * run), radar2(o2, 101 + 2 * run);
    RoadTracker road1(map, options, 1, signals), road2(map, options, 1, signals);
    EkfTracker singer1(options.off_road, 1), singer2(options.off_road, 1);
    const double theta0 = 0.7 * run;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector2d target = drive.truth[k];
      const auto [uav1, uav2] = test::orbitingUavs(target, theta0, options.off_road.Ts, k);
      const auto z1 = radar1.sample(target, uav1);
      const auto z2 = radar2.sample(target, uav2);
      road1.step(z1, uav1, radar1.noiseCovariance());
      road2.step(z2, uav2, radar2.noiseCovariance());
      singer1.step(z1, uav1, radar1.noiseCovariance());
      singer2.step(z2, uav2, radar2.noiseCovariance());
      record(road1, road2, drive, k, result.road, &result.max_off_road_error_road);
      record(singer1, singer2, drive, k, result.singer);
    }
  }
  return result;
}

}  // namespace standoff::tracking::test
