#pragma once
// A private temporary directory, removed with everything in it when the object goes away: for
// work that must leave nothing on disk (`standoff run --check` converting an OSM file).
#include <string>

namespace standoff::cosim {

class ScratchDir {
 public:
  // Creates <system temp dir>/standoff-<purpose>-XXXXXX; throws OutputError if it cannot.
  explicit ScratchDir(const std::string& purpose);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace standoff::cosim
