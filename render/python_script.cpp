#include "render/python_script.h"

#include <cstdlib>

#include "common/subprocess.h"

namespace standoff::render {
namespace {

bool hasMatplotlib(const std::string& python) {
  try {
    return common::runCapturingOutput({python, "-c", "import matplotlib, numpy"}, 4096)
        .exit.succeeded();
  } catch (const common::SubprocessError&) {
    return false;
  }
}

}  // namespace

std::string findPythonWithMatplotlib() {
  if (const char* python = std::getenv("STANDOFF_PYTHON"); python && *python) {
    return hasMatplotlib(python) ? python : "";
  }
  // A pyenv or virtualenv python3 first on PATH often lacks Debian's python3-matplotlib.
  for (const std::string& candidate :
       {common::findOnPath("python3"), std::string("/usr/bin/python3")}) {
    if (!candidate.empty() && hasMatplotlib(candidate)) return candidate;
  }
  return "";
}

std::string runPythonScript(const std::string& python, const std::string& script,
                            const std::vector<std::string>& args, size_t max_chars) {
  std::vector<std::string> argv = {python, script};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string output;
  try {
    const common::CapturedRun run = common::runCapturingOutput(argv, max_chars + 256);
    if (run.exit.succeeded()) return "";
    output = run.output;
  } catch (const common::SubprocessError& e) {
    return e.what();
  }
  while (!output.empty() && output.back() == '\n') output.pop_back();
  if (output.empty()) output = "exited with an error and no output";
  if (output.size() > max_chars) output = "..." + output.substr(output.size() - max_chars);
  return output;
}

}  // namespace standoff::render
