// Reading a SUMO network (loadRoadNetwork) and building the trackers' road map from it, on
// synthetic grid networks of 10 x 10 to 60 x 60 junctions (two lanes each way, a dozen internal
// lanes and sixteen connections per junction, as netconvert writes a grid): 2,000 to 86,000
// edges with the internal ones. The time must grow linearly with the file (complexity fit ~N);
// peak_rss_MiB is the process's peak resident set after each size (the sizes run in increasing
// order, so it is the peak of the largest read so far: run one benchmark per invocation, with
// --benchmark_filter, to compare memory).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sumo_net/road_map_builder.h"
#include "sumo_net/road_network.h"

namespace standoff::sumo_net {
namespace {

namespace fs = std::filesystem;

std::string point(double x, double y) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2f,%.2f", x, y);
  return text;
}

// A k x k grid 200 m apart in netconvert's layout.
std::string gridNetwork(int k) {
  const double d = 200;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<net version=\"1.9\">\n";
  xml += "  <location netOffset=\"0.00,0.00\" convBoundary=\"0.00,0.00," +
         point(d * (k - 1), d * (k - 1)) + "\" origBoundary=\"0,0,1,1\" projParameter=\"!\"/>\n";
  auto id = [](int i, int j) { return "J" + std::to_string(i) + "_" + std::to_string(j); };
  auto edge = [&](int i, int j, int di, int dj) {
    const std::string e = id(i, j) + "to" + id(i + di, j + dj);
    xml += "  <edge id=\"" + e + "\" from=\"" + id(i, j) + "\" to=\"" + id(i + di, j + dj) +
           "\" priority=\"-1\">\n";
    for (int lane = 0; lane < 2; ++lane) {
      const double off = 1.6 + 3.2 * lane;
      const double x0 = d * i + dj * off, y0 = d * j - di * off;
      const double x1 = d * (i + di) + dj * off, y1 = d * (j + dj) - di * off;
      xml += "    <lane id=\"" + e + "_" + std::to_string(lane) + "\" index=\"" +
             std::to_string(lane) + "\" speed=\"13.89\" length=\"185.00\" shape=\"" +
             point(x0 + di * 7, y0 + dj * 7) + " " + point(x1 - di * 7, y1 - dj * 7) + "\"/>\n";
    }
    xml += "  </edge>\n";
    for (int c = 0; c < 4; ++c)
      xml += "  <connection from=\"" + e + "\" to=\"" + e + "\" fromLane=\"" +
             std::to_string(c % 2) + "\" toLane=\"" + std::to_string(c % 2) +
             "\" via=\":" + id(i + di, j + dj) + "_" + std::to_string(c) +
             "_0\" dir=\"s\" state=\"M\"/>\n";
  };
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      if (i + 1 < k) edge(i, j, 1, 0), edge(i + 1, j, -1, 0);
      if (j + 1 < k) edge(i, j, 0, 1), edge(i, j + 1, 0, -1);
      const double x = d * i, y = d * j;
      for (int n = 0; n < 12; ++n)
        xml += "  <edge id=\":" + id(i, j) + "_" + std::to_string(n) +
               "\" function=\"internal\">\n    <lane id=\":" + id(i, j) + "_" + std::to_string(n) +
               "_0\" index=\"0\" speed=\"6.51\" length=\"9.03\" shape=\"" + point(x - 7, y + 1.6) +
               " " + point(x - 2, y + 2.5) + " " + point(x + 1.6, y + 7) + "\"/>\n  </edge>\n";
      xml += "  <junction id=\"" + id(i, j) + "\" type=\"priority\" x=\"" + point(x, y) +
             "\" y=\"0\" incLanes=\"a b c d\" intLanes=\"e f\" shape=\"" + point(x - 8, y - 8) +
             " " + point(x + 8, y - 8) + " " + point(x + 8, y + 8) + " " + point(x - 8, y + 8) +
             "\"/>\n";
    }
  xml += "</net>\n";
  // The x attribute above carries "x,y": keep it a plain number.
  for (size_t at = xml.find(" x=\""); at != std::string::npos; at = xml.find(" x=\"", at + 1)) {
    const size_t comma = xml.find(',', at);
    const size_t quote = xml.find('"', at + 4);
    if (comma < quote) xml.erase(comma, quote - comma);
  }
  return xml;
}

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// The synthetic network of size k, written once per size to a temporary file.
class GridFile {
 public:
  explicit GridFile(int k)
      : path_(fs::temp_directory_path() /
              ("standoff_bench_grid_" + std::to_string(::getpid()) + ".net.xml")),
        xml_(gridNetwork(k)) {
    std::ofstream(path_) << xml_;
  }
  ~GridFile() { fs::remove(path_); }
  std::string path() const { return path_.string(); }
  size_t bytes() const { return xml_.size(); }

 private:
  fs::path path_;
  std::string xml_;
};

// Reads the size's network every iteration, building the road map from it too when asked.
void readNetwork(benchmark::State& state, bool build_road_map) {
  const GridFile file(static_cast<int>(state.range(0)));
  size_t edges = 0;
  for (auto _ : state) {
    const RoadNetwork net = loadRoadNetwork(file.path());
    edges = net.edges.size();
    if (build_road_map) benchmark::DoNotOptimize(buildRoadMap(net).laneCount());
    benchmark::DoNotOptimize(edges);
  }
  state.SetComplexityN(static_cast<int64_t>(file.bytes()));
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["file_MB"] = static_cast<double>(file.bytes()) / 1e6;
  state.counters["peak_rss_MiB"] = peakRssMiB();
}

// 10 x 10 to 60 x 60 junctions, in increasing order (peak_rss_MiB is the running peak).
void gridSizes(benchmark::internal::Benchmark* b) {
  b->Arg(10)->Arg(20)->Arg(40)->Arg(60)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
}

void BM_ReadNetwork(benchmark::State& state) { readNetwork(state, false); }
BENCHMARK(BM_ReadNetwork)->Apply(gridSizes);

void BM_ReadNetworkAndBuildRoadMap(benchmark::State& state) { readNetwork(state, true); }
BENCHMARK(BM_ReadNetworkAndBuildRoadMap)->Apply(gridSizes);

}  // namespace
}  // namespace standoff::sumo_net
