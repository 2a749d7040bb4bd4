// The batch's report (runs.jsonl read back, report.json, report.md and the box plot, as a batch
// writes them at its end) over synthetic batches of 100 to 4,000 runs: the time must grow
// linearly with the runs (benchmark's complexity fit, BigO ~ N) so that a 1,000-run batch
// stays cheap to report. peak_rss_MiB is the process's peak resident set after each size; the
// sizes run in increasing order, so it is the peak of the largest report so far (memory must
// grow linearly too).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "batch/report.h"

namespace standoff::batch {
namespace {

namespace fs = std::filesystem;

// A run record with every metric the report reads, for both laws.
nlohmann::json syntheticRun(int run, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> value(1.0, 20.0);
  nlohmann::json record = {{"run", run}, {"status", "ok"}, {"seed", 1000 + run}};
  for (const char* law : {"nmpc", "lvfg"}) {
    nlohmann::json& g = record["guidance"][law];
    for (const MetricSpec& m : reportMetrics()) {
      const std::string name = m.name;
      const size_t dot = name.find('.');
      if (dot == std::string::npos)
        g[name] = value(rng);
      else
        g[name.substr(0, dot)][name.substr(dot + 1)] = value(rng);
    }
    g["per_uav"] = nlohmann::json::array({{{"uav", 0}}, {{"uav", 1}}});
  }
  record["timing_s"] = {{"total", value(rng)}};
  return record;
}

void BM_BatchReport(benchmark::State& state) {
  const int runs = static_cast<int>(state.range(0));
  const fs::path dir =
      fs::temp_directory_path() / ("standoff_report_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::mt19937_64 rng(7);
    std::ofstream log(dir / "runs.jsonl");
    for (int i = 0; i < runs; ++i) log << syntheticRun(i, rng).dump() << "\n";
  }
  std::vector<int> expected(runs);
  for (int i = 0; i < runs; ++i) expected[i] = i;
  std::string figure_warning;
  for (auto _ : state) {
    benchmark::DoNotOptimize(writeReports(dir.string(), expected, figure_warning));
  }
  if (!figure_warning.empty()) state.SkipWithError(figure_warning.c_str());
  state.SetComplexityN(runs);
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  fs::remove_all(dir);
}
BENCHMARK(BM_BatchReport)
    ->RangeMultiplier(4)
    ->Range(64, 4096)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

}  // namespace
}  // namespace standoff::batch
