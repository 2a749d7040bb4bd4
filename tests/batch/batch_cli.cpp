#include "batch/batch_cli.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "batch/report.h"
#include "batch/run_log.h"

namespace standoff::test {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

std::string freshTestDir(const std::string& name) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = testing::TempDir() + "standoff_batch_" + std::to_string(::getpid()) +
                          "_" + (info ? std::string(info->name()) + "_" : "") + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

common::Subprocess startStandoffCli(const std::vector<std::string>& args,
                                    const std::string& stderr_path) {
  std::vector<std::string> argv = {STANDOFF_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  common::SubprocessOptions options;
  options.stdout_to = common::OutputTarget::null();
  options.stderr_to = common::OutputTarget::file(stderr_path);
  return common::Subprocess::spawn(argv, options);
}

int waitForExit(common::Subprocess& process) {
  const common::ProcessExit exit = process.wait();
  return exit.signalled ? 128 + exit.signal : exit.exit_code;
}

BatchCliResult runStandoffCli(const std::vector<std::string>& args) {
  const std::string err_path = freshTestDir("stderr") + "/stderr.txt";
  const common::ProcessExit exit = startStandoffCli(args, err_path).wait();
  BatchCliResult r;
  r.signalled = exit.signalled;
  r.exit_code = exit.signalled ? -1 : exit.exit_code;
  r.err = readText(err_path);
  return r;
}

int completeLines(const std::string& path) {
  const std::string text = readText(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

std::vector<nlohmann::json> deterministicRecords(const std::string& runs_jsonl) {
  std::vector<nlohmann::json> records =
      batch::deduplicateRuns(batch::readRunLog(runs_jsonl).records);
  for (auto& r : records) {
    r.erase("timing_s");
    if (!r.contains("guidance")) continue;
    for (auto& [law, m] : r["guidance"].items()) {
      m.erase("solve_us_mean");
      m.erase("solve_us_p99");
    }
  }
  return records;
}

nlohmann::json deterministicReport(const std::string& report_json) {
  return batch::withoutWallClockMetrics(nlohmann::json::parse(readText(report_json)));
}

std::vector<std::string> smallBatchArgs(const std::string& out, int runs) {
  return {"batch",
          "--runs",
          std::to_string(runs),
          "--seed",
          "7",
          "--duration",
          "40",
          "--guidance",
          "both",
          "--set",
          "control.warmup_s=10",
          "--set",
          "traffic.warmup_s=30",
          "--out",
          out,
          "--no-progress"};
}

}  // namespace standoff::test
