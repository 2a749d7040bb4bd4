#include "render/python_script.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "render/video_sink.h"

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

std::string runPythonScript(const std::string& python, const std::string& script,
                            const std::vector<std::string>& args, size_t max_chars) {
  std::string command = shellQuote(python) + " " + shellQuote(script);
  for (const std::string& a : args) command += " " + shellQuote(a);
  std::string output;
  if (runCapture(command, output) == 0) return "";
  while (!output.empty() && output.back() == '\n') output.pop_back();
  if (output.empty()) output = "exited with an error and no output";
  if (output.size() > max_chars) output = "..." + output.substr(output.size() - max_chars);
  return output;
}

}  // namespace standoff::render
