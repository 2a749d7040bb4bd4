#include "cosim/run_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "cosim/errors.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStagingPrefix = ".standoff-staging-";

// The nearest folder of `p` (itself or an ancestor) that exists, or empty if something that is
// not a folder is in the way.
fs::path nearestExistingFolder(fs::path p) {
  p = fs::absolute(p).lexically_normal();
  std::error_code ec;
  while (!p.empty()) {
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) return fs::is_directory(st) ? p : fs::path();
    if (p == p.root_path()) return {};
    p = p.parent_path();
  }
  return {};
}

bool processAlive(long pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

void removeStaleStaging(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + std::strlen(kStagingPrefix), &end, 10);
    if (*end == '\0' && !processAlive(pid)) fs::remove_all(entry.path(), ec);
  }
}

// rename(2), falling back to copy + remove across file systems (a --video on another disk).
void moveInto(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  fs::rename(from, to, ec);
  if (!ec) return;
  if (ec != std::errc::cross_device_link)
    throw OutputError(to.string() + ": cannot move the output into place (" + ec.message() + ")");
  const fs::path partial = to.string() + ".partial-" + std::to_string(::getpid());
  fs::copy(from, partial, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (!ec) fs::rename(partial, to, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove_all(partial, ignore);
    throw OutputError(to.string() + ": cannot write the output (" + ec.message() + ")");
  }
  fs::remove_all(from, ec);
}

}  // namespace

const std::vector<std::string>& runOutputNames() {
  static const std::vector<std::string> names = {
      "summary.json", "timeseries.csv", "scenario.yaml", "chase.mp4",   "figures",
      "sumo",         "tracks.geojson", "traffic.csv",   "signals.csv", "buildings.csv"};
  return names;
}

const std::vector<std::string>& videoFileExtensions() {
  static const std::vector<std::string> extensions = {".mp4", ".mkv", ".mov", ".avi"};
  return extensions;
}

void checkOutputDirectory(const std::string& dir, const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(option + " " + dir + ": exists and is not a directory");
  const fs::path existing = nearestExistingFolder(dir);
  if (existing.empty())
    throw InputError(option + " " + dir + ": cannot be created (a file is in the way)");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(option + " " + dir + ": not writable (" + std::strerror(errno) + " at " +
                     existing.string() + ")");
}

void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions, const std::string& run_dir) {
  const fs::path p = fs::absolute(path).lexically_normal();
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string list;
    for (const auto& e : extensions) list += (list.empty() ? "" : ", ") + e;
    throw InputError(option + " " + path + ": the file name must end in " + list);
  }
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(option + " " + path + ": exists and is not a regular file");
  const fs::path run = fs::absolute(run_dir).lexically_normal();
  for (const std::string& name : runOutputNames()) {
    if (name == "chase.mp4") continue;  // the default video path is the run's own
    const fs::path own = run / name;
    const auto rel = p.lexically_relative(own);
    if (p == own || (!rel.empty() && *rel.begin() != ".."))
      throw InputError(option + " " + path + ": would overwrite the run's own " + name);
  }
  checkOutputDirectory(p.parent_path().string(), option);
}

RunFolder::RunFolder(std::string dir) : dir_(fs::absolute(dir).lexically_normal()) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw OutputError("--out " + dir + ": cannot create the directory (" + ec.message() + ")");
  removeStaleStaging(dir_);
  staging_ = dir_ / (kStagingPrefix + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw OutputError("--out " + dir + ": cannot write (" + ec.message() + ")");
}

RunFolder::~RunFolder() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void RunFolder::carryOver(const fs::path& from, const std::string& relative) {
  std::error_code ec;
  if (!fs::exists(from, ec)) return;
  const fs::path to = staging_ / relative;
  fs::create_directories(to.parent_path(), ec);
  if (fs::exists(to, ec)) return;
  // A link (or a copy), not a move: a run that fails must not lose what it carried.
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy(from, to, fs::copy_options::recursive, ec);
  if (ec) throw OutputError(to.string() + ": cannot write (" + ec.message() + ")");
}

std::string RunFolder::publishedPath(const std::string& path) const {
  if (path.empty()) return path;
  const fs::path p = fs::absolute(path).lexically_normal();
  const fs::path rel = p.lexically_relative(staging_);
  if (rel.empty() || *rel.begin() == "..") return path;
  return (dir_ / rel).string();
}

void RunFolder::publishElsewhere(const std::string& staged_name, const fs::path& to) {
  elsewhere_.emplace_back(staged_name, to);
}

namespace {

// An exclusive flock on DIR itself for the duration of a commit: two runs finishing at once into
// the same DIR used to interleave their removes and moves, so DIR mixed the two runs' outputs (or
// one failed with "Directory not empty", exit 4). Serialised, the last commit wins whole.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir)
      : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    while (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_;
};

}  // namespace

void RunFolder::commit() {
  std::error_code ec;
  const FolderLock lock(dir_);
  for (const auto& [name, to] : elsewhere_) moveInto(staging_ / name, to);
  for (const std::string& name : runOutputNames()) {
    fs::remove_all(dir_ / name, ec);
    if (ec) throw OutputError((dir_ / name).string() + ": cannot replace (" + ec.message() + ")");
  }
  // summary.json (first in the list) is moved last: a reader that sees it sees the whole run.
  const auto& names = runOutputNames();
  for (auto name = names.rbegin(); name != names.rend(); ++name)
    if (fs::exists(staging_ / *name, ec)) moveInto(staging_ / *name, dir_ / *name);
  fs::remove_all(staging_, ec);
  committed_ = true;
}

}  // namespace standoff::cosim
