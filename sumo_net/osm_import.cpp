#include "sumo_net/osm_import.h"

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

#include "common/atomic_file.h"
#include "common/subprocess.h"

namespace standoff::sumo_net {
namespace {

namespace fs = std::filesystem;

std::runtime_error osmError(const std::string& path, const std::string& problem) {
  return std::runtime_error("OSM file '" + path + "': " + problem);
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

// The file's bytes; a file that cannot be opened is reported through makeError(reason).
template <class MakeError>
std::string readAll(const std::string& path, MakeError makeError) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw makeError("cannot be opened: " + std::string(std::strerror(errno)));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::string sumoTypemapPath(const std::string& file_name) {
  // SUMO_HOME wins (a self-built SUMO); otherwise the Debian package's location.
  if (const char* home = std::getenv("SUMO_HOME")) {
    const fs::path candidate = fs::path(home) / "data/typemap" / file_name;
    std::error_code ec;
    if (fs::exists(candidate, ec)) return candidate.string();
  }
  return "/usr/share/sumo/data/typemap/" + file_name;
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

std::string runSumoTool(const std::vector<std::string>& args, const std::string& log_path) {
  common::SubprocessOptions to_log;
  to_log.stdout_to = common::OutputTarget::file(log_path);
  to_log.stderr_to = common::OutputTarget::sameAsStdout();
  try {
    const common::ProcessExit exit = common::Subprocess::spawn(args, to_log).wait();
    return exit.succeeded() ? std::string() : exit.describe();
  } catch (const common::SubprocessError& e) {
    throw std::runtime_error(e.what());
  }
}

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
  std::string typemaps = sumoTypemapPath("osmNetconvert.typ.xml");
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

  // A temporary name unique per process and call (same extension: netconvert gzips by it):
  // concurrent conversions never see a half-written network, and the commit is atomic.
  common::AtomicFile network(output.string());
  const std::string log = (fs::path(cache_dir) / ("osm-" + hash + ".log")).string();
  std::vector<std::string> args = {"netconvert", "--osm-files", osm_path, "-t", typemaps};
  for (const std::string& option : conversionOptions()) args.push_back(option);
  args.push_back("-o");
  args.push_back(network.temporaryPath());

  std::string failed;
  try {
    failed = runSumoTool(args, log);
  } catch (const std::runtime_error& e) {
    throw osmError(osm_path, e.what());
  }
  if (!failed.empty() || !fs::is_regular_file(network.temporaryPath(), ec)) {
    if (failed.empty()) failed = "exit status 0 but no network written";
    const std::string error = lastErrorLine(log);
    // The usual reason on a small or special map: every way's type is outside the typemaps or
    // closed to passenger cars (e.g. highway=raceway, which SUMO's default typemap keeps for vip).
    const std::string hint = error.find("No edges loaded") != std::string::npos
                                 ? " (no way of the file is a road open to passenger cars under "
                                   "the typemaps; --osm-typemap can add types)"
                                 : "";
    throw osmError(osm_path, "netconvert failed (" + failed + "): " + error + hint +
                                 " (full log: " + log + ")");
  }
  try {
    network.commit();
  } catch (const common::WriteError&) {
    throw osmError(osm_path, "converted network cannot be moved to '" + output.string() + "'");
  }
  return output.string();
}

}  // namespace standoff::sumo_net
