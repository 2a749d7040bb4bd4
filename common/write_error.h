#pragma once
// An output could not be written (disk full, I/O error, no permission). Thrown by the file
// helpers of every module; cosim::OutputError is this type (cosim/errors.h), so `standoff run`
// maps it to exit status 4 wherever it was thrown.
#include <stdexcept>

namespace standoff::common {

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace standoff::common
