// Golden outputs: the default and `paper` scenarios on three seeds must give the committed
// summary.json (wall-clock fields aside) and timeseries.csv (its solve_us column aside; stored
// gzipped) exactly. A change of behaviour shows up here; regenerate only on an intended change, and
// say why in the commit: `STANDOFF_UPDATE_GOLDEN=1 build/tests/e2e/e2e_test
// --gtest_filter='Golden*'`.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "sumo_net/file_bytes.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

struct GoldenCase {
  std::string scenario;  // "default" or a file under config/
  int seed;
};

// gtest names a failing case by this, not by the struct's bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.scenario << " seed " << c.seed; }

std::string goldenDir(const GoldenCase& c) {
  return std::string(STANDOFF_TEST_DATA_DIR) + "/golden/" + c.scenario + "-seed" +
         std::to_string(c.seed);
}

// The summary without what varies from machine to machine or clone to clone.
nlohmann::json comparable(nlohmann::json s) {
  s = withoutTiming(s);
  s["network"].erase("path");
  s.erase("version");
  return s;
}

// The timeseries without its wall-clock column.
std::string withoutSolveTimes(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  int column = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cs(line);
    std::string cell;
    while (std::getline(cs, cell, ',')) cells.push_back(cell);
    if (column < 0)
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == "solve_us") column = static_cast<int>(i);
    if (column >= 0 && column < static_cast<int>(cells.size())) cells.erase(cells.begin() + column);
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, OutputsEqualTheCommittedOnes) {
  const GoldenCase& c = GetParam();
  const std::string out = freshDir("run");
  std::string args =
      "run --no-progress --duration 150 --seed " + std::to_string(c.seed) + " --out " + out;
  if (c.scenario != "default")
    args += " --config " + std::string(STANDOFF_SOURCE_DIR) + "/config/" + c.scenario + ".yaml";
  // STANDOFF_GOLDEN_BINARY runs another build (e.g. the commit before a refactor) instead.
  CliResult r;
  if (const char* other = std::getenv("STANDOFF_GOLDEN_BINARY")) {
    const int status = std::system((std::string(other) + " " + args + " 2>/dev/null").c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  } else {
    r = runStandoff(args);
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json summary = comparable(readJson(out + "/summary.json"));
  const std::string series = withoutSolveTimes(readFile(out + "/timeseries.csv"));
  const std::string dir = goldenDir(c);
  if (std::getenv("STANDOFF_UPDATE_GOLDEN")) {
    fs::create_directories(dir);
    writeFile(dir + "/summary.json", summary.dump(2) + "\n");
    // Compressed (a third of the size); -n keeps the bytes independent of the time of writing.
    writeFile(dir + "/timeseries.csv", series);
    ASSERT_EQ(std::system(("gzip -9 -n -f " + dir + "/timeseries.csv").c_str()), 0);
    GTEST_SKIP() << "golden outputs written to " << dir;
  }
  ASSERT_TRUE(fs::exists(dir + "/summary.json")) << "no golden outputs in " << dir;
  EXPECT_EQ(summary, readJson(dir + "/summary.json")) << "summary.json differs from " << dir;
  const std::string expected =
      sumo_net::readPossiblyGzippedFile(dir + "/timeseries.csv.gz", "golden timeseries");
  if (series != expected) {
    // Name the first row that differs rather than dumping both files.
    std::istringstream a(series), b(expected);
    std::string la, lb;
    int row = 0;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++row;
    ADD_FAILURE() << "timeseries.csv differs from " << dir << " first at line " << row + 1
                  << "\n  now:    " << la << "\n  golden: " << lb;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Golden,
                         testing::Values(GoldenCase{"default", 1}, GoldenCase{"default", 2},
                                         GoldenCase{"default", 3}, GoldenCase{"paper", 1},
                                         GoldenCase{"paper", 2}, GoldenCase{"paper", 3}),
                         [](const auto& test_case) {  // not `info`: gtest's own parameter
                           return test_case.param.scenario + "_seed" +
                                  std::to_string(test_case.param.seed);
                         });

}  // namespace
}  // namespace standoff::test
