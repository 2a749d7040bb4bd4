#pragma once
// `standoff merge`: joins the runs.jsonl of sharded batches (or sharded sweeps) into one
// directory with the report an unsharded batch would have written.
#include <string>
#include <vector>

namespace standoff::batch {

struct MergeResult {
  int records = 0;     // distinct runs in the merged runs.jsonl
  int duplicates = 0;  // records dropped as duplicates (same run index and seed)
  int missing = 0;     // expected runs no input has
  int failed = 0;
  std::vector<std::string> warnings;  // e.g. why the box plot is missing
};

// Throws BatchError when an input has no runs.jsonl, the inputs come from different batches
// (seed, run arguments, duration or sweep differ), or `out_dir` is one of the inputs.
MergeResult mergeBatches(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace standoff::batch
