#pragma once
// --sweep KEY=v1,v2,...: one batch per value (run with --set KEY=v) in DIR/sweep-<value>/, and
// DIR/report.json / report.md with the values side by side.
#include "batch/batch_runner.h"

namespace standoff::batch {

struct SweepResult {
  BatchStatus status = BatchStatus::Completed;
  std::vector<BatchResult> batches;  // one per value run so far, in value order
};

// `progress` receives each value's batch progress; `on_value(index)` is called before value
// `index` starts (for a heading). Writes DIR/sweep.json first (what merge needs), and the side-
// by-side report when every value's batch completed.
SweepResult runSweep(const BatchOptions& options, const SweepSpec& sweep,
                     const ProgressCallback& progress = {},
                     const std::function<void(size_t)>& on_value = {},
                     const volatile std::sig_atomic_t* stop = nullptr);

// The options of one sweep value's batch.
BatchOptions sweepValueOptions(const BatchOptions& options, const SweepSpec& sweep, size_t value);

// Writes DIR/report.json and DIR/report.md from DIR/sweep-<value>/report.json.
nlohmann::json writeSweepReports(const std::string& dir, const SweepSpec& sweep);

// DIR/sweep.json, when DIR is a sweep; false otherwise.
bool readSweepSpec(const std::string& dir, SweepSpec& sweep);

}  // namespace standoff::batch
