#include "render/figures.h"

#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "common/resources.h"
#include "render/python_script.h"

namespace standoff::render {

const std::vector<std::string>& figureFileNames() {
  // Each as a bitmap and as vector PDF (for papers).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const char* stem : {"target_velocity", "trajectories", "relative_trajectories",
                             "standoff_distance", "phase_difference", "controls"})
      for (const char* ext : {".png", ".pdf"}) all.push_back(std::string(stem) + ext);
    return all;
  }();
  return names;
}

std::string figuresScriptPath() {
  return common::resourcePath("figures.py", "STANDOFF_FIGURES_SCRIPT");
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
  const std::string failure = runPythonScript(python, script, {run_dir, out_dir});
  if (!failure.empty()) throw std::runtime_error(run_dir + ": figures failed: " + failure);
}

}  // namespace standoff::render
