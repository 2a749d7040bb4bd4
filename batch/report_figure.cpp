#include "batch/report_figure.h"

#include <unistd.h>

#include <cstdlib>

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
  const std::string failure = render::runPythonScript(python, script, {runs_jsonl, png_path}, 200);
  if (failure.empty()) return "";
  return "box plot failed (" + failure + "); report_boxplot.png skipped";
}

}  // namespace standoff::batch
