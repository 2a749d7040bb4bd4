#include "batch/merge.h"

#include <filesystem>
#include <fstream>
#include <numeric>

#include "batch/batch_runner.h"
#include "batch/run_log.h"
#include "batch/sweep.h"
#include "common/atomic_file.h"

namespace standoff::batch {
namespace fs = std::filesystem;
namespace {

nlohmann::json readIdentity(const std::string& dir) {
  std::ifstream in(dir + "/batch.json");
  if (!in) return nlohmann::json();
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return nlohmann::json();
  // Checked here so that a batch.json of another shape is named, not a JSON library exception.
  if (!j.is_object())
    throw BatchError(dir + "/batch.json: not a batch description (expected a JSON object)");
  if (j.contains("runs") && !(j["runs"].is_number_integer() && j["runs"].get<int64_t>() >= 1 &&
                              j["runs"].get<int64_t>() <= kMaxRuns))
    throw BatchError(dir + "/batch.json: key 'runs' is not an integer in [1, 1000000]");
  return j;
}

// The batch description all inputs share (shard dropped), or a BatchError naming the culprit.
nlohmann::json commonIdentity(const std::vector<std::string>& inputs) {
  nlohmann::json common;
  std::string first;
  for (const std::string& dir : inputs) {
    nlohmann::json id = readIdentity(dir);
    if (id.is_null()) continue;  // an old or hand-made directory: trust its runs.jsonl
    id.erase("shard");
    if (common.is_null()) {
      common = id;
      first = dir;
      continue;
    }
    for (const char* key : {"seed", "run_args", "duration_s", "runs"}) {
      if (common.value(key, nlohmann::json()) != id.value(key, nlohmann::json())) {
        throw BatchError(dir + " and " + first + " are different batches (their " + key +
                         " differ: " + id.value(key, nlohmann::json()).dump() + " vs " +
                         common.value(key, nlohmann::json()).dump() + ")");
      }
    }
  }
  return common;
}

void mergeOne(const std::vector<std::string>& inputs, const std::string& out_dir,
              MergeResult& result) {
  std::vector<nlohmann::json> all;
  for (const std::string& dir : inputs) {
    const std::string log = dir + "/runs.jsonl";
    if (!fs::exists(log)) throw BatchError(log + ": not found (is " + dir + " a batch output?)");
    try {
      RunLogContents c = readRunLog(log);  // read-only: a torn line is skipped, not truncated
      for (auto& r : c.records) all.push_back(std::move(r));
    } catch (const std::runtime_error& e) {
      throw BatchError(e.what());
    }
  }
  std::vector<nlohmann::json> runs;
  try {
    runs = deduplicateRuns(all);
  } catch (const std::runtime_error& e) {
    throw BatchError(std::string("merge: ") + e.what());
  }
  result.records += static_cast<int>(runs.size());
  result.duplicates += static_cast<int>(all.size() - runs.size());

  const nlohmann::json identity = commonIdentity(inputs);
  std::vector<int> expected;
  if (identity.contains("runs")) {
    expected.resize(identity["runs"].get<int>());
    std::iota(expected.begin(), expected.end(), 0);
  } else {
    for (const auto& r : runs) expected.push_back(r["run"].get<int>());
  }

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw BatchError(out_dir + ": cannot create: " + ec.message());
  std::string lines;
  for (const auto& r : runs)
    lines += r.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  common::writeFileAtomically(out_dir + "/runs.jsonl", lines);
  if (!identity.is_null()) {
    // Unsharded: `standoff batch` with the same options on the merged directory resumes the
    // missing runs.
    nlohmann::json merged = identity;
    merged["shard"] = {{"index", 0}, {"count", 1}};
    common::writeFileAtomically(out_dir + "/batch.json", merged.dump(2) + "\n");
  }
  std::string warning;
  const nlohmann::json report = writeReports(out_dir, expected, warning);
  if (!warning.empty()) result.warnings.push_back(warning);
  result.missing += static_cast<int>(report["runs"]["missing"].size());
  result.failed += report["runs"]["failed"].get<int>();
}

bool sameDirectory(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

}  // namespace

MergeResult mergeBatches(const std::vector<std::string>& inputs, const std::string& out_dir) {
  if (inputs.empty()) throw BatchError("merge: no input directories");
  for (const std::string& dir : inputs)
    if (sameDirectory(dir, out_dir))
      throw BatchError("merge: --out " + out_dir + " is also an input; choose a new directory");
  MergeResult result;
  SweepSpec sweep;
  if (!readSweepSpec(inputs.front(), sweep)) {
    mergeOne(inputs, out_dir, result);
    return result;
  }
  for (const std::string& dir : inputs) {
    SweepSpec other;
    if (!readSweepSpec(dir, other) || other.key != sweep.key || other.values != sweep.values)
      throw BatchError(dir + " is not a sweep of " + sweep.key + " over the same values as " +
                       inputs.front());
  }
  for (const std::string& value : sweep.values) {
    std::vector<std::string> value_inputs;
    for (const std::string& dir : inputs)
      value_inputs.push_back(dir + "/" + sweepDirectoryName(value));
    mergeOne(value_inputs, out_dir + "/" + sweepDirectoryName(value), result);
  }
  common::writeFileAtomically(
      out_dir + "/sweep.json",
      nlohmann::json{{"key", sweep.key}, {"values", sweep.values}}.dump(2) + "\n");
  writeSweepReports(out_dir, sweep);
  return result;
}

}  // namespace standoff::batch
