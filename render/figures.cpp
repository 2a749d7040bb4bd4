#include "render/figures.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "render/video_sink.h"

#ifndef STANDOFF_FIGURES_SCRIPT_DEFAULT
#define STANDOFF_FIGURES_SCRIPT_DEFAULT "render/figures.py"
#endif

namespace standoff::render {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command, returning its exit status and combined output.
int runCapture(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool hasMatplotlib(const std::string& python) {
  std::string out;
  return runCapture(shellQuote(python) + " -c 'import matplotlib, numpy'", out) == 0;
}

}  // namespace

const std::vector<std::string>& figureFileNames() {
  static const std::vector<std::string> names = {
      "target_velocity.png",   "trajectories.png",     "relative_trajectories.png",
      "standoff_distance.png", "phase_difference.png", "controls.png"};
  return names;
}

std::string figuresScriptPath() {
  if (const char* override_path = std::getenv("STANDOFF_FIGURES_SCRIPT");
      override_path && *override_path) {
    return override_path;
  }
  return STANDOFF_FIGURES_SCRIPT_DEFAULT;
}

std::string findPythonWithMatplotlib() {
  if (const char* python = std::getenv("STANDOFF_PYTHON"); python && *python) {
    return hasMatplotlib(python) ? python : "";
  }
  // A pyenv or virtualenv python3 first on PATH often lacks Debian's python3-matplotlib.
  for (const std::string& candidate : {findOnPath("python3"), std::string("/usr/bin/python3")}) {
    if (!candidate.empty() && hasMatplotlib(candidate)) return candidate;
  }
  return "";
}

void writeFigures(const std::string& run_dir, const std::string& out_dir) {
  const std::string script = figuresScriptPath();
  if (::access(script.c_str(), R_OK) != 0) {
    throw std::runtime_error(script + ": figures script not found (set STANDOFF_FIGURES_SCRIPT)");
  }
  const std::string python = findPythonWithMatplotlib();
  if (python.empty()) {
    throw std::runtime_error(
        "figures: no python3 with matplotlib found (apt-get install python3-matplotlib, or set "
        "STANDOFF_PYTHON)");
  }
  std::string output;
  const int status = runCapture(shellQuote(python) + " " + shellQuote(script) + " " +
                                    shellQuote(run_dir) + " " + shellQuote(out_dir),
                                output);
  if (status != 0) {
    while (!output.empty() && output.back() == '\n') output.pop_back();
    if (output.size() > 800) output = "..." + output.substr(output.size() - 800);
    throw std::runtime_error(run_dir + ": figures failed: " + output);
  }
}

}  // namespace standoff::render
