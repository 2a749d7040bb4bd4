#include "common/resources.h"

#include <cstdlib>
#include <filesystem>

namespace standoff::common {
namespace fs = std::filesystem;

const std::string& resourceDir() {
  static const std::string dir = [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return std::string();
    fs::path folder = exe.parent_path();
    for (int up = 0; up <= 3 && !folder.empty(); ++up) {
      const fs::path candidate = folder / "share" / "standoff";
      if (fs::is_directory(candidate, ec)) return candidate.string();
      if (folder == folder.root_path()) break;
      folder = folder.parent_path();
    }
    return std::string();
  }();
  return dir;
}

std::string resourcePath(const std::string& name, const char* env_override) {
  if (env_override) {
    if (const char* value = std::getenv(env_override); value && *value) return value;
  }
  if (resourceDir().empty()) return {};
  return (fs::path(resourceDir()) / name).string();
}

}  // namespace standoff::common
