// same_batch_results A B: exit 0 when two batch output directories hold the same results, with
// the comparison of the batch end-to-end tests (tests/batch/batch_cli.h): the run records of
// runs.jsonl and report.json, both without their wall-clock fields. Otherwise prints the first
// differing line of each and exits 1. For the Slurm test, which is a shell script.
#include <cstdio>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "batch/batch_cli.h"

namespace {

// The first line where the two texts differ, or "" when they are equal.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(sa, la));
    const bool more_b = static_cast<bool>(std::getline(sb, lb));
    if (!more_a && !more_b) return "";
    if (!more_a || !more_b || la != lb)
      return "line " + std::to_string(line) + ": '" + (more_a ? la : "<end>") + "' vs '" +
             (more_b ? lb : "<end>") + "'";
  }
}

bool same(const char* what, const nlohmann::json& a, const nlohmann::json& b) {
  const std::string diff = firstDifference(a.dump(2), b.dump(2));
  if (!diff.empty())
    std::fprintf(stderr, "same_batch_results: %s differ at %s\n", what, diff.c_str());
  return diff.empty();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: same_batch_results DIR_A DIR_B\n");
    return 2;
  }
  const std::string a = argv[1], b = argv[2];
  try {
    const bool records =
        same("run records", standoff::test::deterministicRecords(a + "/runs.jsonl"),
             standoff::test::deterministicRecords(b + "/runs.jsonl"));
    const bool report = same("report.json", standoff::test::deterministicReport(a + "/report.json"),
                             standoff::test::deterministicReport(b + "/report.json"));
    return records && report ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "same_batch_results: %s\n", e.what());
    return 2;
  }
}
