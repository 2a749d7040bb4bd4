#include "batch/report_figure.h"

#include <unistd.h>

#include <cstdlib>

#include "common/atomic_file.h"
#include "common/resources.h"
#include "render/python_script.h"

namespace standoff::batch {

std::string boxplotScriptPath() {
  return common::resourcePath("boxplot.py", "STANDOFF_BOXPLOT_SCRIPT");
}

std::string writeBoxplot(const std::string& runs_jsonl, const std::string& png_path) {
  const std::string script = boxplotScriptPath();
  if (::access(script.c_str(), R_OK) != 0)
    return script + ": box-plot script not found (set STANDOFF_BOXPLOT_SCRIPT); figure skipped";
  const std::string python = render::findPythonWithMatplotlib();
  if (python.empty())
    return "no python3 with matplotlib (apt-get install python3-matplotlib, or set "
           "STANDOFF_PYTHON); report_boxplot.png skipped";
  // Whole or not at all: the script writes a temporary ending in .png (matplotlib picks the
  // format by it), published only when the script succeeded.
  common::AtomicFile png(png_path);
  const std::string failure =
      render::runPythonScript(python, script, {runs_jsonl, png.temporaryPath()}, 200);
  if (!failure.empty()) return "box plot failed (" + failure + "); report_boxplot.png skipped";
  try {
    png.commit();
  } catch (const common::WriteError& e) {
    return std::string(e.what()) + "; report_boxplot.png skipped";
  }
  return "";
}

}  // namespace standoff::batch
