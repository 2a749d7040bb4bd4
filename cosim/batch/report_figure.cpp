#include "cosim/batch/report_figure.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "render/figures.h"

#ifndef STANDOFF_BOXPLOT_SCRIPT_DEFAULT
#define STANDOFF_BOXPLOT_SCRIPT_DEFAULT "render/boxplot.py"
#endif

namespace standoff::batch {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int runCapture(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string boxplotScriptPath() {
  if (const char* p = std::getenv("STANDOFF_BOXPLOT_SCRIPT"); p && *p) return p;
  return STANDOFF_BOXPLOT_SCRIPT_DEFAULT;
}

std::string writeBoxplot(const std::string& runs_jsonl, const std::string& png_path) {
  const std::string script = boxplotScriptPath();
  if (::access(script.c_str(), R_OK) != 0)
    return script + ": box-plot script not found (set STANDOFF_BOXPLOT_SCRIPT); figure skipped";
  const std::string python = render::findPythonWithMatplotlib();
  if (python.empty())
    return "no python3 with matplotlib (apt-get install python3-matplotlib, or set "
           "STANDOFF_PYTHON); report_boxplot.png skipped";
  std::string output;
  const int status = runCapture(shellQuote(python) + " " + shellQuote(script) + " " +
                                    shellQuote(runs_jsonl) + " " + shellQuote(png_path),
                                output);
  if (status == 0) return "";
  while (!output.empty() && output.back() == '\n') output.pop_back();
  const size_t last = output.rfind('\n');
  if (last != std::string::npos) output = output.substr(last + 1);
  return "box plot failed (" + output + "); report_boxplot.png skipped";
}

}  // namespace standoff::batch
