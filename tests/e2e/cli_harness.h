#pragma once
// Runs the real `standoff` binary as a user would and captures what it says.
#include <string>

#include <nlohmann/json.hpp>

namespace standoff::test {

struct CliResult {
  int exit_code = -1;
  bool signalled = false;
  std::string err;  // stderr
};

// `args` is appended to the binary's path and run through the shell, after `shell_prefix`
// (e.g. "ulimit -v 4000000; ").
CliResult runStandoff(const std::string& args, const std::string& shell_prefix = "");
// A fresh, empty directory under the test temp dir.
std::string freshDir(const std::string& name);
std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
nlohmann::json readJson(const std::string& path);
// The summary without the wall-clock parts (timing_s, solve_us_*), for determinism checks.
nlohmann::json withoutTiming(nlohmann::json summary);
// A TCP port on loopback that nothing listens on right now.
int freeLoopbackPort();

}  // namespace standoff::test
