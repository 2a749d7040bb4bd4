#pragma once
// Outputs appear whole or not at all: written under a temporary name beside the target, then
// renamed (atomic on POSIX within a folder), so a killed writer never leaves a half-written file
// under the final name. One scheme for every writer: our own streams, and programs (ffmpeg,
// netconvert) that write a path they are given.
#include <string>

#include "common/write_error.h"

namespace standoff::common {

// One file being written: the writer fills temporaryPath(), commit() publishes it under path().
// The temporary name is unique per process and object and keeps the final name's extension
// (`a.net.xml.gz` -> `a.partial-<pid>-<n>.net.xml.gz`), for writers that choose their format by
// it. Destroyed without commit(), the temporary is removed and path() is left as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return temporary_; }

  // Renames the temporary onto path(), replacing an older file. Throws WriteError naming path()
  // when the rename fails (the temporary is then removed).
  void commit();
  // Removes the temporary; path() is untouched. Idempotent.
  void discard() noexcept;

 private:
  std::string path_;
  std::string temporary_;
  bool pending_ = true;
};

// `content` under `path`, whole or not at all. Throws WriteError naming `path`.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace standoff::common
