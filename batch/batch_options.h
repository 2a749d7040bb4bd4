#pragma once
// What one `standoff batch` (or one shard of it, or one value of a sweep) runs.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace standoff::batch {

// --shard I/K: this process runs the runs i with i % K == I.
struct Shard {
  int index = 0;  // I, 0 <= I < K
  int count = 1;  // K >= 1; 1 = unsharded
};
// Parses "I/K"; empty string on success, else what is wrong.
std::string parseShard(const std::string& text, Shard& shard);

// Run i's seed: derived from (batch seed, i) only, so it does not depend on --jobs or --shard;
// kept in 1..2^31-1 because SUMO's seed is an int.
int64_t batchRunSeed(uint64_t batch_seed, int run_index);

// The run indices of `shard` among 0..runs-1.
std::vector<int> shardRunIndices(int runs, const Shard& shard);

// Most runs one batch may plan (its bookkeeping holds one index per run of this process's shard).
constexpr int kMaxRuns = 1000000;
// Most worker processes at once: each is a whole simulation; more would exhaust the process table.
constexpr int kMaxJobs = 1024;

struct BatchOptions {
  int runs = 0;             // total runs of the whole batch (all shards together); in [1, kMaxRuns]
  uint64_t seed = 1;        // batch seed; run i uses batchRunSeed(seed, i)
  int jobs = 1;             // concurrent `standoff run` worker processes; in [1, kMaxJobs]
  Shard shard;              // default 0/1: every run
  double duration_s = 600;  // simulated seconds per run (forwarded as --duration)
  // Wall seconds a run may take before it is killed and recorded as failed. 0 = automatic:
  // 120 s + 20 x duration_s (a run is ~10x faster than real time here; 20x leaves room for a
  // loaded machine without letting a hung SUMO stall the batch forever).
  double run_timeout_s = 0;
  std::string out_dir;     // DIR: runs.jsonl, batch.json, report.*, runs/run-<i>/
  std::string executable;  // binary whose `run` sub-command is spawned; "" = this process's
  // This program's own entry point (argv as main() gets it), set by the CLI. With it, and no
  // `executable`, a worker is a fork of this process that calls it, not a new process of the
  // same binary: that saves loading standoff's ~260 shared libraries again for every run and
  // for the preflight (~0.2 s each on this machine).
  std::function<int(const std::vector<std::string>& argv)> worker_main;
  // Arguments forwarded to every `standoff run` after `run --seed S --out D --duration T
  // --no-progress`, e.g. {"--guidance", "both", "--set", "nmpc.horizon=8"}.
  std::vector<std::string> run_args;
  // Test hook: this run index gets an invalid --set, so its worker fails for real (exit 2)
  // without touching the others. -1 = none. Set from $STANDOFF_BATCH_FAIL_RUN by the CLI.
  int forced_failure_run = -1;

  // Empty when valid, else "field: reason".
  std::string validate() const;
  double effectiveRunTimeout() const {
    return run_timeout_s > 0 ? run_timeout_s : 120.0 + 20.0 * duration_s;
  }
};

// --sweep KEY=v1,v2,...
struct SweepSpec {
  std::string key;
  std::vector<std::string> values;
};
// Empty string on success, else what is wrong.
std::string parseSweep(const std::string& text, SweepSpec& sweep);
// Directory name of one sweep value: "sweep-<value>" with characters outside [A-Za-z0-9._-+]
// replaced by '_' (a value like "a/b" must not escape DIR).
std::string sweepDirectoryName(const std::string& value);

}  // namespace standoff::batch
