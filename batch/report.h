#pragma once
// The batch's statistical report: per metric of summary.json, each law's mean with a 95 %
// Student-t interval, the paired difference NMPC - LVFG, and per-run wins. report.json is a pure
// function of the run records (sorted keys, no timestamps), so a merged sharded batch gives the
// same bytes as the unsharded one.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace standoff::batch {

inline constexpr const char* kBatchReportSchema = "standoff.batch_report.v1";
inline constexpr const char* kSweepReportSchema = "standoff.sweep_report.v1";

struct MetricSpec {
  const char* name;  // a key of the law's object; dotted for a nested one ("prediction_rmse_m.2")
  bool higher_is_better;  // min_separation_m (farther apart is safer), measured_frac
  bool wall_clock;        // timing metrics differ between machines and runs of the same seed
  // Set for a metric whose best value is not an extreme: closer to it is better (target_nees: a
  // consistent filter's mean NEES is the dimension, 2).
  std::optional<double> ideal = std::nullopt;
};

// "higher", "lower" or "closer to 2": which way a metric is better.
std::string betterText(const MetricSpec& spec);

// The metrics of the report, in report order.
const std::vector<MetricSpec>& reportMetrics();

// `records`: one per run (deduplicated, any order; sorted by run index inside).
// `expected_runs`: the run indices the batch (or merged shards) should contain; the report lists
// those without a record as missing.
nlohmann::json buildReport(const std::vector<nlohmann::json>& records,
                           const std::vector<int>& expected_runs);

// The report without the wall-clock metrics (solve_us_*), for comparing reports across machines.
nlohmann::json withoutWallClockMetrics(nlohmann::json report);

// One sweep value and the report of its batch.
struct SweepEntry {
  std::string value;
  nlohmann::json report;
};
nlohmann::json buildSweepReport(const std::string& key, const std::vector<SweepEntry>& entries);

// Markdown renderings of the two reports. `figure` is the box-plot file name beside report.md,
// or "" when there is none.
std::string reportMarkdown(const nlohmann::json& report, const std::string& figure);
std::string sweepReportMarkdown(const nlohmann::json& sweep_report);

// Serialisation used for report.json: sorted keys (nlohmann objects are ordered maps), 2-space
// indent, trailing newline.
std::string reportJsonText(const nlohmann::json& report);

}  // namespace standoff::batch
