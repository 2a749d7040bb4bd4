#pragma once
// Outputs appear whole or not at all: written to a temporary name beside the target, then
// renamed (atomic on POSIX), so a killed run never leaves a half-written file under the final name.
// Failures throw OutputError (cosim/errors.h).
#include <string>

namespace standoff::cosim {

void writeFileAtomically(const std::string& path, const std::string& content);
// The temporary name used for `path` (for streams written incrementally, renamed at the end).
std::string temporaryPathFor(const std::string& path);
void commitTemporary(const std::string& path);

}  // namespace standoff::cosim
