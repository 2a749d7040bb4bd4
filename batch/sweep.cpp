#include "batch/sweep.h"

#include <filesystem>
#include <fstream>

#include "batch/report.h"
#include "common/atomic_file.h"

namespace standoff::batch {

BatchOptions sweepValueOptions(const BatchOptions& options, const SweepSpec& sweep, size_t value) {
  BatchOptions o = options;
  o.out_dir = options.out_dir + "/" + sweepDirectoryName(sweep.values[value]);
  o.run_args.push_back("--set");
  o.run_args.push_back(sweep.key + "=" + sweep.values[value]);
  return o;
}

bool readSweepSpec(const std::string& dir, SweepSpec& sweep) {
  std::ifstream in(dir + "/sweep.json");
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("key") || !j.contains("values") ||
      !j["key"].is_string() || !j["values"].is_array())
    return false;
  for (const auto& v : j["values"])
    if (!v.is_string()) return false;
  sweep.key = j["key"].get<std::string>();
  sweep.values = j["values"].get<std::vector<std::string>>();
  return true;
}

nlohmann::json writeSweepReports(const std::string& dir, const SweepSpec& sweep) {
  std::vector<SweepEntry> entries;
  for (const std::string& value : sweep.values) {
    const std::string path = dir + "/" + sweepDirectoryName(value) + "/report.json";
    std::ifstream in(path);
    nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    if (report.is_discarded()) throw BatchError(path + ": missing or unreadable report");
    entries.push_back({value, report});
  }
  const nlohmann::json report = buildSweepReport(sweep.key, entries);
  common::writeFileAtomically(dir + "/report.json", reportJsonText(report));
  common::writeFileAtomically(dir + "/report.md", sweepReportMarkdown(report));
  return report;
}

SweepResult runSweep(const BatchOptions& options, const SweepSpec& sweep,
                     const ProgressCallback& progress, const std::function<void(size_t)>& on_value,
                     const volatile std::sig_atomic_t* stop) {
  if (const std::string bad = options.validate(); !bad.empty()) throw BatchError(bad);
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw BatchError(options.out_dir + ": cannot create: " + ec.message());
  SweepSpec existing;
  if (readSweepSpec(options.out_dir, existing) &&
      (existing.key != sweep.key || existing.values != sweep.values)) {
    throw BatchError(options.out_dir +
                     ": holds a sweep of a different key or values; use "
                     "another --out");
  }
  common::writeFileAtomically(
      options.out_dir + "/sweep.json",
      nlohmann::json{{"key", sweep.key}, {"values", sweep.values}}.dump(2) + "\n");
  SweepResult result;
  for (size_t v = 0; v < sweep.values.size(); ++v) {
    if (on_value) on_value(v);
    result.batches.push_back(runBatch(sweepValueOptions(options, sweep, v), progress, stop));
    if (result.batches.back().status == BatchStatus::Interrupted) {
      result.status = BatchStatus::Interrupted;
      return result;
    }
  }
  writeSweepReports(options.out_dir, sweep);
  return result;
}

}  // namespace standoff::batch
