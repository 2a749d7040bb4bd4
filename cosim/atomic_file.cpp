#include "cosim/atomic_file.h"

#include "cosim/errors.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace standoff::cosim {

std::string temporaryPathFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

void commitTemporary(const std::string& path) {
  if (std::rename(temporaryPathFor(path).c_str(), path.c_str()) != 0)
    throw OutputError(path + ": cannot write (rename failed)");
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  {
    std::ofstream out(temporaryPathFor(path), std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(path + ": cannot write");
    out << content;
    out.flush();
    if (!out) throw OutputError(path + ": write failed (disk full?)");
  }
  commitTemporary(path);
}

}  // namespace standoff::cosim
