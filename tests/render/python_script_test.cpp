#include "render/python_script.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/subprocess.h"

namespace standoff::render {
namespace {

class PythonScript : public ::testing::Test {
 protected:
  void SetUp() override {
    python_ = common::findOnPath("python3");
    if (python_.empty()) GTEST_SKIP() << "no python3 on PATH";
    script_ = ::testing::TempDir() + "/python_script_" + std::to_string(::getpid()) + ".py";
    // Prints its arguments one a line; fails when the first one is "fail".
    std::ofstream(script_) << "import sys\n"
                              "print('\\n'.join(sys.argv[1:]))\n"
                              "sys.exit(1 if sys.argv[1:2] == ['fail'] else 0)\n";
  }
  void TearDown() override { std::remove(script_.c_str()); }
  std::string python_, script_;
};

TEST_F(PythonScript, SuccessReturnsNothing) {
  EXPECT_EQ(runPythonScript(python_, script_, {"a", "b"}), "");
}

TEST_F(PythonScript, FailureReturnsTheScriptsOutput) {
  EXPECT_EQ(runPythonScript(python_, script_, {"fail", "why"}), "fail\nwhy");
}

TEST_F(PythonScript, ArgumentsAreNotParsedByAShell) {
  // A file name with quotes, $ and backquotes reaches the script as it is.
  const std::string odd = "it's $HOME `id` \"x\"; y";
  EXPECT_EQ(runPythonScript(python_, script_, {"fail", odd}), "fail\n" + odd);
}

TEST_F(PythonScript, FailureOutputIsCutToItsTail) {
  const std::string failure =
      runPythonScript(python_, script_, {"fail", std::string(5000, 'x')}, 100);
  EXPECT_EQ(failure, "..." + std::string(100, 'x'));
}

TEST_F(PythonScript, MissingInterpreterIsNamed) {
  const std::string failure = runPythonScript("/nonexistent-dir/python3", script_, {});
  EXPECT_NE(failure.find("/nonexistent-dir/python3"), std::string::npos) << failure;
}

}  // namespace
}  // namespace standoff::render
