#include "common/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace standoff::common {
namespace {

// `dir/stem.ext...` -> `dir/stem.partial-<pid>-<n>.ext...`: the extension starts at the first dot
// of the file name that is not its first character (`.hidden` has none).
std::string temporaryNameFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const size_t name_begin = path.rfind('/') == std::string::npos ? 0 : path.rfind('/') + 1;
  size_t dot = path.find('.', name_begin + 1);
  if (dot == std::string::npos || name_begin >= path.size()) dot = path.size();
  return path.substr(0, dot) + ".partial-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++) + path.substr(dot);
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_(temporaryNameFor(path_)) {}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  if (!pending_) throw WriteError(path_ + ": cannot write (already committed or discarded)");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discard();
    throw WriteError(path_ + ": cannot write (rename failed: " + why + ")");
  }
  pending_ = false;
}

void AtomicFile::discard() noexcept {
  if (!pending_) return;
  pending_ = false;
  std::remove(temporary_.c_str());
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.temporaryPath(), std::ios::binary | std::ios::trunc);
    if (!out) throw WriteError(path + ": cannot write");
    out << content;
    out.flush();
    if (!out) throw WriteError(path + ": write failed (disk full?)");
  }
  file.commit();
}

}  // namespace standoff::common
