#include "sumo_net/osm_import.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace standoff::sumo_net {
namespace {

namespace fs = std::filesystem;

std::runtime_error osmError(const std::string& path, const std::string& problem) {
  return std::runtime_error("OSM file '" + path + "': " + problem);
}

std::string typemapPath() {
  // SUMO_HOME wins (a self-built SUMO); otherwise the Debian package's location.
  if (const char* home = std::getenv("SUMO_HOME")) {
    const fs::path candidate = fs::path(home) / "data/typemap/osmNetconvert.typ.xml";
    std::error_code ec;
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  return "/usr/share/sumo/data/typemap/osmNetconvert.typ.xml";
}

// The osmBuild.py defaults (see the module's notes). Part of the cache key, so changing them
// invalidates earlier conversions.
const std::vector<std::string>& conversionOptions() {
  static const std::vector<std::string> options = {
      "--geometry.remove", "--roundabouts.guess", "--ramps.guess", "--junctions.join",
      "--tls.guess-signals", "--tls.discard-simple", "--tls.join", "--keep-edges.by-vclass",
      "passenger", "--keep-edges.components", "1",
      // Without SUMO_HOME netconvert fetches XML schemas from the web (and fails offline).
      "--xml-validation", "never"};
  return options;
}

std::string lastErrorLine(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, last_error, last_line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last_line = line;
    if (line.rfind("Error:", 0) == 0) last_error = line;
  }
  return !last_error.empty() ? last_error : last_line;
}

// Runs argv[0] found on PATH with stdout and stderr appended to log_path; returns the wait status
// or -1 if it could not be started (errno kept in *spawn_error).
int runLogged(const std::vector<std::string>& args, const std::string& log_path, int* spawn_error) {
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    *spawn_error = rc;
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      *spawn_error = errno;
      return -1;
    }
  }
  return status;
}

// The file's bytes; a file that cannot be opened is reported through makeError(reason).
template <class MakeError>
std::string readAll(const std::string& path, MakeError makeError) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw makeError("cannot be opened: " + std::string(std::strerror(errno)));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::string fnv1aHex(const std::string& bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string convertOsm(const std::string& osm_path, const std::string& cache_dir,
                       const std::vector<std::string>& extra_typemaps) {
  std::error_code ec;
  if (!fs::is_regular_file(osm_path, ec)) throw osmError(osm_path, "file does not exist");
  std::string key =
      readAll(osm_path, [&](const std::string& why) { return osmError(osm_path, why); });
  for (const std::string& option : conversionOptions()) key += '\0' + option;
  std::string typemaps = typemapPath();
  for (const std::string& typemap : extra_typemaps) {
    const auto typemapError = [&](const std::string& why) {
      return std::runtime_error("typemap '" + typemap + "': " + why);
    };
    if (!fs::is_regular_file(typemap, ec)) throw typemapError("file does not exist");
    if (typemap.find(',') != std::string::npos)
      throw typemapError("netconvert cannot take a file name with a comma");
    key += '\0' + readAll(typemap, typemapError);
    typemaps += "," + typemap;
  }
  const std::string hash = fnv1aHex(key);
  key.clear();

  fs::create_directories(cache_dir, ec);
  if (ec) throw osmError(osm_path, "cache directory '" + cache_dir + "' cannot be created");
  const fs::path output = fs::path(cache_dir) / ("osm-" + hash + ".net.xml.gz");
  if (fs::is_regular_file(output, ec)) return output.string();

  // A temporary name unique per process and call: concurrent conversions never see a
  // half-written network, and the rename below is atomic.
  static std::atomic<unsigned> call_counter{0};
  const fs::path temporary =
      fs::path(cache_dir) / ("osm-" + hash + ".tmp" + std::to_string(getpid()) + "-" +
                             std::to_string(call_counter++) + ".net.xml.gz");
  const std::string log = (fs::path(cache_dir) / ("osm-" + hash + ".log")).string();
  std::vector<std::string> args = {"netconvert", "--osm-files", osm_path, "-t", typemaps};
  for (const std::string& option : conversionOptions()) args.push_back(option);
  args.push_back("-o");
  args.push_back(temporary.string());

  int spawn_error = 0;
  const int status = runLogged(args, log, &spawn_error);
  if (status < 0)
    throw osmError(osm_path,
                   "netconvert cannot be started: " + std::string(std::strerror(spawn_error)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::is_regular_file(temporary, ec)) {
    fs::remove(temporary, ec);
    const std::string why = WIFEXITED(status)
                                ? "exit status " + std::to_string(WEXITSTATUS(status))
                                : "killed by signal " + std::to_string(WTERMSIG(status));
    const std::string error = lastErrorLine(log);
    // The usual reason on a small or special map: every way's type is outside the typemaps or
    // closed to passenger cars (e.g. highway=raceway, which SUMO's default typemap keeps for vip).
    const std::string hint = error.find("No edges loaded") != std::string::npos
                                 ? " (no way of the file is a road open to passenger cars under "
                                   "the typemaps; --osm-typemap can add types)"
                                 : "";
    throw osmError(osm_path,
                   "netconvert failed (" + why + "): " + error + hint + " (full log: " + log + ")");
  }
  fs::rename(temporary, output, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw osmError(osm_path, "converted network cannot be moved to '" + output.string() + "'");
  }
  return output.string();
}

}  // namespace standoff::sumo_net
