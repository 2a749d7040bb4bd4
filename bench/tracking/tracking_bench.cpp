// Hot-path costs of the tracking module: one EKF step and the track fusions.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "tracking/ekf.h"
#include "tracking/radar.h"
#include "tracking/singer_model.h"
#include "tracking/track_fusion.h"

namespace standoff::tracking {
namespace {

// A settled track of a target orbited at 500 m, and the matching measurements.
struct Scenario {
  Ekf ekf{EkfOptions{}};
  Radar radar{RadarOptions{}, 1};
  std::vector<Measurement> measurements;
  std::vector<Eigen::Vector2d> uavs;

  Scenario() {
    for (int k = 0; k < 1024; ++k) {
      const double theta = 0.04 * k;
      const Eigen::Vector2d target(5.0 * 0.5 * k, 0.0);
      uavs.push_back(target + 500.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
      measurements.push_back(*radar.sample(target, uavs.back()));
    }
    for (int k = 0; k < 50; ++k) step(k);
  }
  void step(int k) {
    ekf.predict();
    ekf.update(measurements[k], uavs[k], radar.noiseCovariance());
  }
};

void BM_EkfPredictUpdate(benchmark::State& state) {
  Scenario s;
  int k = 50;
  for (auto _ : state) {
    s.step(k);
    k = (k + 1) & 1023;
    benchmark::DoNotOptimize(s.ekf.state());
  }
}
BENCHMARK(BM_EkfPredictUpdate);

void BM_EkfPredict(benchmark::State& state) {
  Scenario s;
  for (auto _ : state) {
    s.ekf.predict();
    benchmark::DoNotOptimize(s.ekf.covariance());
  }
}
BENCHMARK(BM_EkfPredict);

Track trackFromScenario(int steps) {
  Scenario s;
  for (int k = 50; k < 50 + steps; ++k) s.step(k);
  return s.ekf.track();
}

void BM_FuseTwoTracks(benchmark::State& state) {
  const Track a = trackFromScenario(3), b = trackFromScenario(7);
  for (auto _ : state) benchmark::DoNotOptimize(fuseTwoTracks(a, b));
}
BENCHMARK(BM_FuseTwoTracks);

void BM_FuseTracksThreePartners(benchmark::State& state) {
  const Track own = trackFromScenario(3);
  const std::vector<Track> partners = {trackFromScenario(5), trackFromScenario(7),
                                       trackFromScenario(11)};
  FusionOptions options;
  options.criterion = static_cast<IntersectionCriterion>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(fuseTracks(own, partners, options));
}
BENCHMARK(BM_FuseTracksThreePartners)
    ->Arg(static_cast<int>(IntersectionCriterion::MinimiseTrace))
    ->Arg(static_cast<int>(IntersectionCriterion::MinimiseDeterminant));

void BM_SingerProcessNoise(benchmark::State& state) {
  const double alpha = state.range(0) == 0 ? 0.6 : 2.0;  // m = 0.3 series, m = 1 closed form
  for (auto _ : state) benchmark::DoNotOptimize(singerProcessNoise(0.5, alpha, 0.66));
}
BENCHMARK(BM_SingerProcessNoise)->Arg(0)->Arg(1);

}  // namespace
}  // namespace standoff::tracking
