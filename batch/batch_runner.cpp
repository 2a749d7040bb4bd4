#include "batch/batch_runner.h"

#include <time.h>

#include <filesystem>
#include <fstream>
#include <list>
#include <memory>
#include <optional>

#include "batch/report.h"
#include "batch/report_figure.h"
#include "batch/run_log.h"
#include "batch/worker_log.h"
#include "common/atomic_file.h"
#include "common/stopwatch.h"
#include "common/subprocess.h"

namespace standoff::batch {
namespace fs = std::filesystem;
namespace {

using Clock = common::SteadyClock;
using common::secondsSince;

void sleepMilliseconds(int ms) {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  ::nanosleep(&ts, nullptr);  // a signal cuts it short, which is what we want
}

struct Worker {
  int run = 0;
  int64_t seed = 0;
  std::string dir;
  common::Subprocess process;
  Clock::time_point started;
  bool timed_out = false;
};

// libsumo holds one simulation per process, so every run is its own process, never a thread.
// stdout to /dev/null and stderr to `stderr_path`; the worker leads its own process group (a
// terminal's Ctrl-C reaches only the batch, which then stops the workers itself) and is killed by
// the kernel if the batch dies, so a SIGKILL'ed batch leaves no orphan simulations behind.
common::Subprocess startWorker(const BatchOptions& o, const std::vector<std::string>& argv,
                               const std::string& stderr_path) {
  common::SubprocessOptions options;
  options.stdout_to = common::OutputTarget::null();
  options.stderr_to = common::OutputTarget::file(stderr_path);
  options.own_process_group = true;
  options.die_with_parent = true;
  if (o.executable.empty() && o.worker_main)
    return common::Subprocess::forkCall(
        argv.front(), [&o, &argv] { return o.worker_main(argv); }, options);
  return common::Subprocess::spawn(argv, options);
}

std::vector<std::string> workerArgv(const BatchOptions& o, const std::string& exe, int run,
                                    int64_t seed, const std::string& dir) {
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.17g", o.duration_s);
  std::vector<std::string> argv = {exe, "run",        "--seed", std::to_string(seed), "--out",
                                   dir, "--duration", duration, "--no-progress"};
  argv.insert(argv.end(), o.run_args.begin(), o.run_args.end());
  // The hook's key does not exist, so the worker fails the real way: exit 2 with a message.
  if (run >= 0 && run == o.forced_failure_run)
    argv.insert(argv.end(), {"--set", "batch.forced_failure=1"});
  return argv;
}

// What a worker refused with (its last stderr line, without the program's name).
std::string refusal(const std::string& stderr_path, const std::string& fallback) {
  std::string message = lastNonEmptyLine(stderr_path);
  const std::string prefix = "standoff: ";
  if (message.compare(0, prefix.size(), prefix) == 0) message = message.substr(prefix.size());
  return message.empty() ? fallback : message;
}

constexpr const char* kRefused = "the run arguments were refused (standoff run --check)";

// `standoff run --check` with the batch's run arguments, for a batch with no run left to do (a
// finished batch run again: its arguments must still hold). A batch with runs to do checks with
// its first run instead (runBatch).
void preflight(const BatchOptions& o, const std::string& exe) {
  const std::string dir = o.out_dir + "/preflight";
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::vector<std::string> argv = workerArgv(o, exe, -1, batchRunSeed(o.seed, 0), dir);
  argv.push_back("--check");
  common::ProcessExit exit;
  std::string message;
  try {
    // An --osm conversion may take a while, never forever.
    exit = startWorker(o, argv, dir + "/stderr.log").wait(600);
    message = refusal(dir + "/stderr.log", kRefused);
  } catch (const common::SubprocessError& e) {
    exit = common::ProcessExit{false, 127, 0, false};
    message = e.what();
  }
  fs::remove_all(dir, ec);
  if (!exit.succeeded()) throw BatchError(message);
}

// Stops the workers started beside a first run that refused the arguments, and removes their
// folders (runs of this session, never recorded).
void abandon(std::list<Worker>& workers) {
  for (const Worker& w : workers) w.process.kill();
  std::error_code ec;
  for (Worker& w : workers) {
    w.process.wait();
    fs::remove_all(w.dir, ec);
  }
  workers.clear();
}

const char* signalName(int sig) {
  switch (sig) {
    case SIGKILL:
      return "SIGKILL";
    case SIGTERM:
      return "SIGTERM";
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGINT:
      return "SIGINT";
    default:
      return "a signal";
  }
}

nlohmann::json failedRecord(const Worker& w, const std::string& error) {
  return {{"run", w.run}, {"seed", w.seed}, {"status", "failed"}, {"error", error}};
}

// The record of a finished worker: its summary plus run/status, or the failure and why.
nlohmann::json recordOf(const Worker& w, const common::ProcessExit& exit, double timeout_s) {
  const std::string stderr_last = lastNonEmptyLine(w.dir + "/stderr.log");
  const std::string detail = stderr_last.empty() ? "" : ": " + stderr_last;
  if (w.timed_out) {
    char text[96];
    std::snprintf(text, sizeof text, "timed out after %.0f s wall time (--run-timeout)", timeout_s);
    return failedRecord(w, text + detail);
  }
  if (exit.signalled) {
    return failedRecord(w, std::string("killed by ") + signalName(exit.signal) + " (" +
                               std::to_string(exit.signal) + ")" + detail);
  }
  if (exit.exit_code != 0) {
    return failedRecord(w, stderr_last.empty()
                               ? "exited with status " + std::to_string(exit.exit_code)
                               : stderr_last);
  }
  std::ifstream in(w.dir + "/summary.json");
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object())
    return failedRecord(w, "exited 0 but left no readable summary.json");
  summary["run"] = w.run;
  summary["seed"] = w.seed;
  summary["status"] = "ok";
  return summary;
}

void checkIdentity(const BatchOptions& o) {
  const std::string path = o.out_dir + "/batch.json";
  const nlohmann::json wanted = batchIdentity(o);
  std::ifstream in(path);
  if (in) {
    const nlohmann::json existing = nlohmann::json::parse(in, nullptr, false);
    if (existing.is_discarded() || !existing.is_object())
      throw BatchError(path + ": not a batch description (delete it or use another --out)");
    for (const char* key : {"seed", "run_args", "shard", "duration_s"}) {
      if (existing.value(key, nlohmann::json()) != wanted[key]) {
        throw BatchError(o.out_dir + ": holds a different batch (its " + key + " is " +
                         existing.value(key, nlohmann::json()).dump() + ", this one's is " +
                         wanted[key].dump() + "); use another --out to start a new batch");
      }
    }
  }
}

void writeIdentity(const BatchOptions& o) {
  common::writeFileAtomically(o.out_dir + "/batch.json", batchIdentity(o).dump(2) + "\n");
}

}  // namespace

nlohmann::json batchIdentity(const BatchOptions& o) {
  return {{"schema", "standoff.batch.v1"},
          {"seed", o.seed},
          {"runs", o.runs},
          {"duration_s", o.duration_s},
          {"run_args", o.run_args},
          {"shard", {{"index", o.shard.index}, {"count", o.shard.count}}}};
}

nlohmann::json writeReports(const std::string& dir, const std::vector<int>& expected_runs,
                            std::string& figure_warning) {
  const std::string log_path = dir + "/runs.jsonl";
  const std::vector<nlohmann::json> records = deduplicateRuns(readRunLog(log_path).records);
  const nlohmann::json report = buildReport(records, expected_runs);
  figure_warning = writeBoxplot(records, dir + "/report_boxplot.png");
  common::writeFileAtomically(dir + "/report.json", reportJsonText(report));
  common::writeFileAtomically(
      dir + "/report.md",
      reportMarkdown(report, figure_warning.empty() ? "report_boxplot.png" : ""));
  return report;
}

BatchResult runBatch(const BatchOptions& o, const ProgressCallback& progress,
                     const volatile std::sig_atomic_t* stop, double grace_s) {
  if (const std::string bad = o.validate(); !bad.empty()) throw BatchError(bad);
  std::error_code ec;
  fs::create_directories(o.out_dir + "/runs", ec);
  if (ec) throw BatchError(o.out_dir + ": cannot create the output directory: " + ec.message());
  const std::string exe = o.executable.empty() ? common::currentExecutablePath() : o.executable;
  // The identity is written once the arguments have passed, so that the corrected command can
  // run in the same DIR; a different batch's DIR is refused before anything starts.
  checkIdentity(o);
  const double timeout_s = o.effectiveRunTimeout();

  std::unique_ptr<RunLog> log_file;
  std::vector<nlohmann::json> recorded_runs;
  try {
    log_file = std::make_unique<RunLog>(o.out_dir + "/runs.jsonl");
    recorded_runs = deduplicateRuns(log_file->records());
  } catch (const RunLogError& e) {
    // A corrupt line in the middle is not a torn append: it is not ours to repair silently.
    throw BatchError(std::string(e.what()) + " (repair or delete the line, or use another --out)");
  }
  RunLog& log = *log_file;
  const std::vector<int> indices = shardRunIndices(o.runs, o.shard);
  std::vector<int> todo;
  BatchResult result;
  result.total = static_cast<int>(indices.size());
  BatchProgress state;
  state.total = result.total;
  for (int i : indices) {
    if (!log.contains(i)) {
      todo.push_back(i);
      continue;
    }
    ++result.skipped;
  }
  for (const auto& r : recorded_runs)
    if (r.value("status", "") != "ok") ++state.failed;
  state.recorded = result.skipped;

  // The first run to do is the preflight: it is `standoff run` with the preflight's arguments
  // and seed (run --check is the run's own validation and traffic start), so a bad option,
  // scenario key or input file fails it with exit 2 within its first second, as it would fail
  // every run. Then the batch stops at once (exit 2, its message) instead: the runs started
  // beside it are killed, their folders removed, and nothing is recorded. The runs that end
  // before its verdict are recorded once it has come. With nothing left to run, `run --check`.
  const int first_run = todo.empty() ? -1 : todo.front();
  bool verdict_pending = first_run >= 0;
  if (!verdict_pending) {
    preflight(o, exe);
    writeIdentity(o);
  }

  const Clock::time_point session_start = Clock::now();
  std::list<Worker> workers;
  size_t next = 0;
  auto report = [&](const nlohmann::json* finished) {
    if (!progress) return;
    state.running = static_cast<int>(workers.size());
    state.elapsed_s = secondsSince(session_start);
    state.just_finished = finished;
    progress(state);
  };
  auto stopping = [&] { return stop && *stop; };

  std::vector<nlohmann::json> held;
  auto record = [&](const nlohmann::json& r) {
    if (verdict_pending)
      held.push_back(r);
    else
      log.append(r);
    ++state.recorded;
    ++state.finished_session;
    if (r.value("status", "") != "ok") ++state.failed;
    report(&r);
  };
  auto accepted = [&] {
    verdict_pending = false;
    writeIdentity(o);
    for (const nlohmann::json& r : held) log.append(r);
    held.clear();
  };
  auto refused = [&](const std::string& message) {
    abandon(workers);
    for (const nlohmann::json& r : held)
      fs::remove_all(o.out_dir + "/runs/run-" + std::to_string(r.value("run", -1)), ec);
    fs::remove_all(o.out_dir + "/runs/run-" + std::to_string(first_run), ec);
    throw BatchError(message);
  };

  Clock::time_point last_tick = Clock::now();
  report(nullptr);
  while (!stopping() && (next < todo.size() || !workers.empty())) {
    while (!stopping() && workers.size() < static_cast<size_t>(o.jobs) && next < todo.size()) {
      const int run = todo[next++];
      const int64_t seed = batchRunSeed(o.seed, run);
      const std::string dir = o.out_dir + "/runs/run-" + std::to_string(run);
      fs::remove_all(dir, ec);  // leftovers of a run killed in flight by an earlier session
      fs::create_directories(dir, ec);
      if (ec) throw BatchError(dir + ": cannot create: " + ec.message());
      Worker w{run, seed, dir, {}, Clock::now(), false};
      try {
        std::vector<std::string> argv = workerArgv(o, exe, run, seed, dir);
        if (run == first_run) argv.push_back("--batch-first-run");
        w.process = startWorker(o, argv, dir + "/stderr.log");
      } catch (const common::SubprocessError& e) {
        if (run == first_run && verdict_pending) refused(e.what());
        // Recorded like a worker that failed: the batch goes on (fork may fail only briefly).
        record(failedRecord(w, e.what()));
        continue;
      }
      workers.push_back(std::move(w));
    }
    bool any_finished = false;
    for (auto it = workers.begin(); it != workers.end();) {
      const std::optional<common::ProcessExit> exit = it->process.poll();
      if (!exit) {
        if (!it->timed_out && secondsSince(it->started) > timeout_s) {
          it->timed_out = true;
          it->process.kill();
        }
        ++it;
        continue;
      }
      if (stopping()) {  // an interrupted run is not a result: leave it for the resume
        it = workers.erase(it);
        continue;
      }
      const nlohmann::json finished = recordOf(*it, *exit, timeout_s);
      const bool verdict = it->run == first_run && verdict_pending;
      const bool bad_input = verdict && !exit->signalled && exit->exit_code == 2 && !it->timed_out;
      const std::string stderr_path = it->dir + "/stderr.log";
      it = workers.erase(it);
      any_finished = true;
      if (bad_input) refused(refusal(stderr_path, kRefused));
      record(finished);
      if (verdict) accepted();
    }
    if (any_finished) continue;  // start the next runs right away
    sleepMilliseconds(50);
    if (secondsSince(last_tick) >= 0.2) {
      last_tick = Clock::now();
      report(nullptr);
    }
  }

  if (stopping()) {
    for (const Worker& w : workers) w.process.terminate();
    const Clock::time_point asked = Clock::now();
    while (!workers.empty()) {
      for (auto it = workers.begin(); it != workers.end();)
        it = it->process.poll() ? workers.erase(it) : std::next(it);
      if (workers.empty()) break;
      if (secondsSince(asked) > grace_s)
        for (const Worker& w : workers) w.process.kill();
      sleepMilliseconds(20);
    }
    result.status = BatchStatus::Interrupted;
  }

  for (const auto& r : deduplicateRuns(log.records()))
    (r.value("status", "") == "ok" ? result.ok : result.failed)++;
  if (result.status == BatchStatus::Completed)
    writeReports(o.out_dir, indices, result.figure_warning);
  return result;
}

}  // namespace standoff::batch
