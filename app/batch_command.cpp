// `standoff batch`: many chases over random routes, with a statistical report.
#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "app/commands.h"
#include "batch/batch_runner.h"
#include "batch/progress.h"
#include "batch/sweep.h"
#include "common/write_error.h"
#include "cosim/seed_text.h"

namespace standoff::app {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

void onStopSignal(int sig) {
  (void)sig;
  g_stop_requested = 1;
}

void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a pending sleep returns at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct BatchArgs {
  batch::BatchOptions options;
  std::string shard = "0/1";
  std::string seed = "1";
  std::string sweep;
  std::string net, sumocfg, osm, trajectory, config, guidance = "both";
  std::vector<std::string> osm_typemaps;
  std::vector<std::string> sets;
  int uavs = 0;
  bool progress = true;
};

int terminalWidth() {
  winsize ws{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20) return ws.ws_col;
  return 100;
}

// A bar redrawn in place on a terminal; otherwise one line per finished run and every 30 s.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool enabled) : enabled_(enabled), tty_(::isatty(STDERR_FILENO)) {}
  void operator()(const batch::BatchProgress& p) {
    if (!enabled_) return;
    if (p.just_finished && (*p.just_finished)["status"] != "ok") {
      clearBar();
      std::fprintf(stderr, "standoff: run %d failed: %s\n", (*p.just_finished)["run"].get<int>(),
                   p.just_finished->value("error", "").c_str());
    }
    if (tty_) {
      const std::string bar = batch::progressBar(p, terminalWidth() - 1);
      std::fprintf(stderr, "\r%s\033[K", bar.c_str());
      bar_shown_ = true;
    } else if (p.just_finished || p.elapsed_s - last_line_s_ >= 30.0) {
      last_line_s_ = p.elapsed_s;
      std::fprintf(stderr, "standoff: %s\n", batch::progressLine(p).c_str());
    }
    std::fflush(stderr);
  }
  void clearBar() {
    if (bar_shown_) std::fprintf(stderr, "\r\033[K");
    bar_shown_ = false;
  }
  void finishLine() {
    if (bar_shown_) std::fprintf(stderr, "\n");
    bar_shown_ = false;
  }

 private:
  bool enabled_;
  bool tty_;
  bool bar_shown_ = false;
  double last_line_s_ = -1e9;
};

void printResult(const batch::BatchResult& r, const std::string& dir) {
  if (!r.figure_warning.empty())
    std::fprintf(stderr, "standoff: warning: %s\n", r.figure_warning.c_str());
  std::fprintf(stderr,
               "standoff: %s: %d runs recorded (%d ok, %d failed; %d resumed from before)\n",
               dir.c_str(), r.ok + r.failed, r.ok, r.failed, r.skipped);
}

int execute(BatchArgs& a) {
  batch::BatchOptions& o = a.options;
  const auto seed = cosim::parseSeedText(a.seed);
  if (!seed) {
    printError(cosim::seedTextProblem("--seed", a.seed));
    return kExitBadInput;
  }
  o.seed = *seed;
  if (o.out_dir.empty())
    o.out_dir = "out/batch-" + std::to_string(o.seed);  // as run's out/run-<seed>
  if (const std::string bad = batch::parseShard(a.shard, o.shard); !bad.empty()) {
    printError(bad);
    return kExitBadInput;
  }
  if (a.guidance != "both" && a.guidance != "nmpc" && a.guidance != "lvfg") {
    printError("--guidance '" + a.guidance + "': expected nmpc, lvfg or both");
    return kExitBadInput;
  }
  o.run_args.clear();
  if (!a.net.empty()) o.run_args.insert(o.run_args.end(), {"--net", a.net});
  if (!a.sumocfg.empty()) o.run_args.insert(o.run_args.end(), {"--sumocfg", a.sumocfg});
  if (!a.trajectory.empty()) o.run_args.insert(o.run_args.end(), {"--trajectory", a.trajectory});
  if (!a.osm.empty()) {
    o.run_args.insert(o.run_args.end(), {"--osm", a.osm});
    for (const std::string& t : a.osm_typemaps)
      o.run_args.insert(o.run_args.end(), {"--osm-typemap", t});
    // One conversion for the whole batch: every run finds the network in the shared cache.
    o.run_args.insert(o.run_args.end(), {"--osm-cache", o.out_dir + "/osm-cache"});
  }
  if (!a.config.empty()) o.run_args.insert(o.run_args.end(), {"--config", a.config});
  o.run_args.insert(o.run_args.end(), {"--guidance", a.guidance});
  if (a.uavs > 0) o.run_args.insert(o.run_args.end(), {"--uavs", std::to_string(a.uavs)});
  for (const std::string& s : a.sets) o.run_args.insert(o.run_args.end(), {"--set", s});
  if (const char* hook = std::getenv("STANDOFF_BATCH_FAIL_RUN"); hook && *hook)
    o.forced_failure_run = std::atoi(hook);
  o.worker_main = [](const std::vector<std::string>& argv) { return standoffMain(argv); };
  if (const std::string bad = o.validate(); !bad.empty()) {
    printError(bad);
    return kExitBadInput;
  }

  installStopHandlers();
  ProgressPrinter printer(a.progress);
  auto progress = [&printer](const batch::BatchProgress& p) { printer(p); };
  try {
    batch::BatchStatus status;
    if (a.sweep.empty()) {
      const batch::BatchResult r = batch::runBatch(o, progress, &g_stop_requested);
      printer.finishLine();
      status = r.status;
      if (status == batch::BatchStatus::Completed) {
        printResult(r, o.out_dir);
        std::fprintf(stderr, "standoff: report in %s/report.md (and report.json)\n",
                     o.out_dir.c_str());
      }
    } else {
      batch::SweepSpec sweep;
      if (const std::string bad = batch::parseSweep(a.sweep, sweep); !bad.empty()) {
        printError(bad);
        return kExitBadInput;
      }
      auto heading = [&](size_t v) {
        printer.finishLine();
        if (a.progress)
          std::fprintf(stderr, "standoff: sweep %s=%s (%zu/%zu)\n", sweep.key.c_str(),
                       sweep.values[v].c_str(), v + 1, sweep.values.size());
      };
      const batch::SweepResult r = batch::runSweep(o, sweep, progress, heading, &g_stop_requested);
      printer.finishLine();
      status = r.status;
      if (status == batch::BatchStatus::Completed) {
        for (size_t v = 0; v < r.batches.size(); ++v)
          printResult(r.batches[v], batch::sweepValueOptions(o, sweep, v).out_dir);
        std::fprintf(stderr, "standoff: sweep report in %s/report.md (and report.json)\n",
                     o.out_dir.c_str());
      }
    }
    if (status == batch::BatchStatus::Interrupted) {
      std::fprintf(stderr,
                   "standoff: interrupted; runs in flight were stopped. Re-run the same command "
                   "to resume.\n");
      return kExitInterrupted;
    }
    return kExitOk;
  } catch (const batch::BatchError& e) {
    printer.finishLine();
    printError(e.what());
    return kExitBadInput;
  } catch (const common::WriteError& e) {  // runs.jsonl, batch.json, a report: disk full, I/O
    printer.finishLine();
    printError(e.what());
    return kExitOutputFailed;
  }
}

}  // namespace

Action addBatchCommand(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  batch::BatchOptions& o = args->options;
  CLI::App* cmd =
      app.add_subcommand("batch", "many chases over random routes on one network, with a report");
  cmd->add_option("-n,--net,--net-file", args->net,
                  "SUMO network (default: the bundled urban network)");
  cmd->add_option("-c,--sumocfg,--configuration-file", args->sumocfg,
                  "SUMO configuration; its routes are the background traffic");
  cmd->add_option("--osm", args->osm,
                  "OpenStreetMap file, converted once with netconvert (cached in DIR/osm-cache)");
  cmd->add_option("--osm-typemap", args->osm_typemaps,
                  "extra netconvert typemap for --osm (repeatable)");
  cmd->add_option("--trajectory", args->trajectory,
                  "replay this recorded target trajectory in every run (each with its own seed)");
  cmd->add_option("--runs", o.runs, "number of runs of the whole batch (all shards)")->required();
  cmd->add_option("--seed", args->seed, "batch seed; run i's seed is derived from (seed, i)")
      ->type_name("UINT64")
      ->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "concurrent worker processes")->capture_default_str();
  cmd->add_option("--shard", args->shard, "run only the runs i with i % K == I (I/K)")
      ->capture_default_str();
  cmd->add_option("--guidance", args->guidance, "nmpc, lvfg or both")->capture_default_str();
  cmd->add_option("--duration", o.duration_s, "simulated seconds per run")->capture_default_str();
  cmd->add_option("--uavs", args->uavs, "team size (>= 2), default from the scenario (2)");
  cmd->add_option("--config", args->config,
                  "scenario YAML for every run, or a shipped scenario by name (default, paper)");
  cmd->add_option("--set", args->sets, "override one scenario key, KEY=VALUE (repeatable)");
  cmd->add_option("--sweep", args->sweep,
                  "KEY=v1,v2,...: one batch per value in DIR/sweep-<value>/, reports side by side");
  cmd->add_option("--run-timeout", o.run_timeout_s,
                  "wall seconds before a run is killed and recorded as failed (0: 120 + 20 x "
                  "duration)")
      ->capture_default_str();
  cmd->add_option("--out", o.out_dir,
                  "output directory (runs.jsonl, report.md, runs/run-<i>/); default "
                  "out/batch-<seed>");
  cmd->add_flag("!--no-progress", args->progress, "no progress on stderr");
  return [args] { return execute(*args); };
}

}  // namespace standoff::app
