#pragma once
// The error kinds of a run, each with its own exit status (docs/contract.md):
//   InputError      2  bad usage or bad input; the message names the file, option or key
//   SimulationError 3  SUMO failed (declared in traffic_source.h, beside the sources that raise it)
//   OutputError     4  the run's outputs could not be written (disk full, I/O error)
//   Interrupted   130  SIGINT or SIGTERM arrived (see cosim/interrupt.h)
// Anything else that escapes is a bug (exit 1, "internal error").
#include <stdexcept>

#include "common/write_error.h"

namespace standoff::cosim {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file helpers of every module throw common::WriteError (common/atomic_file.h); being the
// same type, it is caught as OutputError however deep below cosim it was thrown.
using OutputError = common::WriteError;

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace standoff::cosim
