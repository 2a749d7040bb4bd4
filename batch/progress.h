#pragma once
// Text of the batch's progress display (the CLI decides where and how often to print it).
#include <string>

#include "batch/batch_runner.h"

namespace standoff::batch {

// "[#######.......]  7/20 done, 1 failed, 2 running, 1m05s elapsed, ETA 2m10s" sized to `width`
// columns, for a terminal redrawn with '\r'.
std::string progressBar(const BatchProgress& p, int width);
// "batch: 7/20 done (1 failed), 2 running, elapsed 1m05s, ETA 2m10s", for logs.
std::string progressLine(const BatchProgress& p);
// "1h02m", "3m05s", "42s"; "?" for negative or non-finite values.
std::string formatDuration(double seconds);
// Remaining wall time from this session's throughput; negative when not yet known.
double estimatedRemainingSeconds(const BatchProgress& p);

}  // namespace standoff::batch
