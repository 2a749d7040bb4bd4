// `standoff merge`: join sharded batch outputs into one report.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "batch/batch_runner.h"
#include "batch/merge.h"
#include "common/write_error.h"

namespace standoff::app {
namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
};

int execute(const MergeArgs& a) {
  try {
    const batch::MergeResult r = batch::mergeBatches(a.inputs, a.out);
    for (const std::string& w : r.warnings)
      std::fprintf(stderr, "standoff: warning: %s\n", w.c_str());
    std::fprintf(stderr,
                 "standoff: merged %zu directories into %s: %d runs (%d failed, %d duplicates "
                 "dropped, %d missing); report in %s/report.md\n",
                 a.inputs.size(), a.out.c_str(), r.records, r.failed, r.duplicates, r.missing,
                 a.out.c_str());
    return kExitOk;
  } catch (const batch::BatchError& e) {
    printError(e.what());
    return kExitBadInput;
  } catch (const common::WriteError& e) {  // runs.jsonl, batch.json, a report: disk full, I/O
    printError(e.what());
    return kExitOutputFailed;
  }
}

}  // namespace

Action addMergeCommand(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd =
      app.add_subcommand("merge", "join the outputs of sharded batches into one report");
  cmd->add_option("dirs", args->inputs, "batch output directories (one per shard)")->required();
  cmd->add_option("--out", args->out, "output directory of the merged batch")->required();
  return [args] { return execute(*args); };
}

}  // namespace standoff::app
