#pragma once
// Runs the real `standoff` binary (batch, merge) for the end-to-end tests of the batch runner.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/subprocess.h"

namespace standoff::test {

struct BatchCliResult {
  int exit_code = -1;
  bool signalled = false;
  std::string err;
};

// Runs `standoff ARGS...` to completion; stdin/stdout on /dev/null, stderr captured.
BatchCliResult runStandoffCli(const std::vector<std::string>& args);
// Starts `standoff ARGS...` in the background with stderr to `stderr_path` (common::Subprocess,
// the launcher the batch itself uses for its workers).
common::Subprocess startStandoffCli(const std::vector<std::string>& args,
                                    const std::string& stderr_path);
// Waits for a background process; exit code, or 128 + signal when killed.
int waitForExit(common::Subprocess& process);

// A fresh, empty directory under the test temp dir (named after the current test).
std::string freshTestDir(const std::string& name);
std::string readText(const std::string& path);
void writeText(const std::string& path, const std::string& text);
// Number of newline characters (complete lines) in a file; 0 when absent.
int completeLines(const std::string& path);
// The run records of a runs.jsonl without wall-clock fields (timing_s, solve_us_*), by run index.
std::vector<nlohmann::json> deterministicRecords(const std::string& runs_jsonl);
// report.json without the solve_us_* metrics.
nlohmann::json deterministicReport(const std::string& report_json);

// The small real-SUMO batch used throughout: 40 s chases with short warm-ups, both laws.
std::vector<std::string> smallBatchArgs(const std::string& out, int runs);

}  // namespace standoff::test
