#pragma once
// `standoff batch`: runs the (shard's) runs as worker processes, records each in runs.jsonl,
// resumes from it, and writes the report when every run is recorded.
#include <csignal>
#include <functional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "batch/batch_options.h"

namespace standoff::batch {

// Bad options or an output directory that cannot be used (exit 2 at the CLI).
struct BatchError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BatchProgress {
  int total = 0;             // runs of this batch (or shard)
  int recorded = 0;          // of those, recorded in runs.jsonl (earlier sessions included)
  int failed = 0;            // of the recorded, failed
  int running = 0;           // worker processes alive now
  int finished_session = 0;  // runs recorded by this session (for the ETA)
  double elapsed_s = 0;      // wall time of this session
  const nlohmann::json* just_finished = nullptr;  // the record just appended, else null
};
using ProgressCallback = std::function<void(const BatchProgress&)>;

enum class BatchStatus {
  Completed,    // every run of the batch (shard) is recorded; reports written
  Interrupted,  // *stop became non-zero: workers were stopped, in-flight runs not recorded
};

struct BatchResult {
  BatchStatus status = BatchStatus::Completed;
  int total = 0;
  int skipped = 0;  // already recorded when the batch started (resume)
  int ok = 0;       // of all recorded
  int failed = 0;
  std::string figure_warning;  // why report_boxplot.png is missing, "" when written
};

// Runs the batch described by `options`. `progress` is called about every 200 ms and after each
// recorded run; `stop` (set from a signal handler) ends the batch early: SIGTERM to the workers,
// then SIGKILL to those still alive after `grace_s`. Throws BatchError for bad options or an
// output directory holding a different batch; common::WriteError when runs.jsonl cannot be
// written.
BatchResult runBatch(const BatchOptions& options, const ProgressCallback& progress = {},
                     const volatile std::sig_atomic_t* stop = nullptr, double grace_s = 10.0);

// DIR/batch.json: what identifies a batch (seed, forwarded run arguments, shard, run count), so
// that a resume or a merge refuses to mix runs of different batches.
nlohmann::json batchIdentity(const BatchOptions& options);

// Reads DIR/runs.jsonl and writes DIR/report.json, DIR/report.md and DIR/report_boxplot.png.
// Returns the report; `figure_warning` says why the figure is missing ("" when written).
nlohmann::json writeReports(const std::string& dir, const std::vector<int>& expected_runs,
                            std::string& figure_warning);

}  // namespace standoff::batch
