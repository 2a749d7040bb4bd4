#pragma once
// What a worker's stderr file says: `standoff run` ends its error output with one line naming the
// problem (docs/contract.md), which is what a failed run's record keeps.
#include <string>

namespace standoff::batch {

// The last non-empty line of a text file (trimmed), or "" when there is none.
std::string lastNonEmptyLine(const std::string& path);

}  // namespace standoff::batch
