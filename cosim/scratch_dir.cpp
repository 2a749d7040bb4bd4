#include "cosim/scratch_dir.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "cosim/errors.h"

namespace standoff::cosim {
namespace fs = std::filesystem;

ScratchDir::ScratchDir(const std::string& purpose) {
  std::error_code ec;
  const fs::path base = fs::temp_directory_path(ec);
  std::string pattern = ((ec ? fs::path("/tmp") : base) / ("standoff-" + purpose + "-XXXXXX"));
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (mkdtemp(name.data()) == nullptr)
    throw OutputError("cannot create a temporary directory " + pattern + ": " +
                      std::strerror(errno));
  path_ = name.data();
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);  // best effort: a destructor cannot report
}

}  // namespace standoff::cosim
