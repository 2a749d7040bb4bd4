#include "render/figures.h"
#include "render/python_script.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "record/timeseries.h"
#include "render/synthetic_chase.h"

namespace standoff::render {
namespace {

TEST(Figures, ScriptWritesEveryExpectedPng) {
  if (findPythonWithMatplotlib().empty()) {
    GTEST_SKIP() << "no python3 with matplotlib (apt-get install python3-matplotlib)";
  }
  const std::string run_dir = ::testing::TempDir() + "/render_figures_run";
  const std::string out_dir = run_dir + "/figures";
  ::mkdir(run_dir.c_str(), 0755);
  {
    std::ofstream out(run_dir + "/timeseries.csv");
    record::writeTimeseriesHeader(out);
    for (const auto& row : test::circlingRecording({"nmpc", "lvfg"}, 30))
      record::writeTimeseriesRow(out, row);
  }
  writeFigures(run_dir, out_dir);
  for (const auto& name : figureFileNames()) {
    const std::string path = out_dir + "/" + name;
    struct stat info;
    ASSERT_EQ(::stat(path.c_str(), &info), 0) << path;
    EXPECT_GT(info.st_size, 5000) << path;
    std::remove(path.c_str());
  }
  std::remove((run_dir + "/timeseries.csv").c_str());
}

TEST(Figures, MissingScriptIsAClearError) {
  ::setenv("STANDOFF_FIGURES_SCRIPT", "/nonexistent/figures.py", 1);
  try {
    writeFigures("/tmp", "/tmp/out");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/figures.py"), std::string::npos) << e.what();
  }
  ::unsetenv("STANDOFF_FIGURES_SCRIPT");
}

TEST(Figures, MissingRecordingMakesTheScriptFail) {
  if (findPythonWithMatplotlib().empty()) GTEST_SKIP() << "no python3 with matplotlib";
  EXPECT_THROW(writeFigures("/nonexistent-run-dir", ::testing::TempDir() + "/figs"),
               std::runtime_error);
}

}  // namespace
}  // namespace standoff::render
