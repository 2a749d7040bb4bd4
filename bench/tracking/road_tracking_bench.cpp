// Costs of road-map-assisted tracking on a large network: the nearest-lane lookup and one
// RoadTracker step (predict, split, update, moments) and prediction, on a netgenerate'd grid of
// 70 x 70 junctions (~19k edges, ~60k lanes with the internal ones).
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "sumo_net/road_map_builder.h"
#include "sumo_net/road_network.h"
#include "tracking/radar.h"
#include "tracking/road_tracker.h"

namespace standoff::tracking {
namespace {

std::shared_ptr<const RoadMap> largeGrid() {
  static const std::shared_ptr<const RoadMap> map = [] {
    char dir[] = "/tmp/standoff_road_bench_XXXXXX";
    if (mkdtemp(dir) == nullptr) throw std::runtime_error("mkdtemp failed");
    const std::string path = std::string(dir) + "/grid.net.xml";
    const std::string command =
        "netgenerate --grid --grid.number=70 --grid.length=100 -o " + path + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("netgenerate failed");
    auto built =
        std::make_shared<const RoadMap>(sumo_net::buildRoadMap(sumo_net::loadRoadNetwork(path)));
    std::remove(path.c_str());
    rmdir(dir);
    return built;
  }();
  return map;
}

void BM_RoadMapNearest(benchmark::State& state) {
  const auto map = largeGrid();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 6900.0);
  std::vector<Eigen::Vector2d> points(1024);
  for (auto& p : points) p = {u(rng), u(rng)};
  const double radius = static_cast<double>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(map->nearest(points[i++ & 1023], radius));
  state.counters["lanes"] = map->laneCount();
}
BENCHMARK(BM_RoadMapNearest)->Arg(10)->Arg(30)->Arg(60);

void BM_RoadMapCandidates(benchmark::State& state) {
  const auto map = largeGrid();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 6900.0);
  std::vector<Eigen::Vector2d> points(1024);
  for (auto& p : points) p = {u(rng), u(rng)};
  LaneMatch out[16];
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(map->candidates(points[i++ & 1023], 60.0, out, 16));
}
BENCHMARK(BM_RoadMapCandidates);

// A car driving straight on through the grid at 12 m/s (lane after lane, the least turning
// successor), observed from 500 m.
struct Drive {
  std::shared_ptr<const RoadMap> map = largeGrid();
  std::vector<Eigen::Vector2d> truth, uav;
  std::vector<std::optional<Measurement>> returns;
  Radar radar{RadarOptions{}, 3};

  Drive() {
    int lane = 0;
    while (map->lane(lane).internal) ++lane;
    double s = 0;
    for (int k = 0; k < 1200; ++k) {
      s += 6.0;
      while (s > map->lane(lane).length_m && !map->lane(lane).successors.empty()) {
        s -= map->lane(lane).length_m;
        int best = map->lane(lane).successors.front();
        double best_turn = 1e9;
        const Eigen::Vector2d t = map->pointAt(lane, map->lane(lane).length_m).tangent;
        for (int next : map->lane(lane).successors) {
          const Eigen::Vector2d n = map->pointAt(next, map->lane(next).length_m).tangent;
          const double turn = std::acos(std::clamp(t.dot(n), -1.0, 1.0));
          if (turn < best_turn) best = next, best_turn = turn;
        }
        lane = best;
      }
      truth.push_back(map->pointAt(lane, s).position);
      uav.push_back(truth.back() + 500.0 * Eigen::Vector2d(std::cos(0.04 * k), std::sin(0.04 * k)));
      returns.push_back(radar.sample(truth.back(), uav.back()));
    }
  }
};

void BM_RoadTrackerStep(benchmark::State& state) {
  Drive d;
  RoadTracker tracker(d.map, RoadTrackerOptions{}, 1);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == d.truth.size()) {
      state.PauseTiming();
      tracker = RoadTracker(d.map, RoadTrackerOptions{}, 1);
      k = 0;
      state.ResumeTiming();
    }
    tracker.step(d.returns[k], d.uav[k], d.radar.noiseCovariance());
    ++k;
    benchmark::DoNotOptimize(tracker.localTrack());
  }
}
BENCHMARK(BM_RoadTrackerStep);

void BM_RoadTrackerPredict(benchmark::State& state) {
  Drive d;
  RoadTracker tracker(d.map, RoadTrackerOptions{}, 1);
  for (int k = 0; k < 200; ++k) tracker.step(d.returns[k], d.uav[k], d.radar.noiseCovariance());
  Eigen::Matrix2Xd positions(2, 21);  // the NMPC's horizon: 20 periods ahead
  const TargetVector x = tracker.localTrack().x;
  for (auto _ : state) {
    tracker.predictPositions(x, positions);
    benchmark::DoNotOptimize(positions.data());
  }
}
BENCHMARK(BM_RoadTrackerPredict);

}  // namespace
}  // namespace standoff::tracking
