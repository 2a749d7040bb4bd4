#include "common/resources.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

namespace standoff::common {
namespace fs = std::filesystem;
namespace {

// The file this code was loaded from: the Python extension module (python/) when it is one, else
// the executable. dladdr names a shared object by the absolute path it was opened with; for the
// executable it gives argv[0]'s spelling, so /proc/self/exe is read instead.
fs::path codeFile(std::error_code& ec) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&resourceDir), &info) && info.dli_fname &&
      info.dli_fname[0] == '/') {
    std::error_code ignored;
    const fs::path object = fs::weakly_canonical(info.dli_fname, ignored);
    const fs::path exe = fs::read_symlink("/proc/self/exe", ignored);
    if (!object.empty() && object != exe) return object;
  }
  return fs::read_symlink("/proc/self/exe", ec);
}

}  // namespace

const std::string& resourceDir() {
  static const std::string dir = [] {
    std::error_code ec;
    const fs::path exe = codeFile(ec);
    if (ec || exe.empty()) return std::string();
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
