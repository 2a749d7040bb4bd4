#include "common/subprocess.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fcntl.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace standoff::common {
namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/common_subprocess_" + std::to_string(::getpid()) + "_" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(SubprocessForkCall, EndsWithTheBodysStatusAndItsOutputGoesWhereAsked) {
  const std::string err = tempPath("fork_call_stderr");
  SubprocessOptions options;
  options.stderr_to = OutputTarget::file(err);
  Subprocess child = Subprocess::forkCall(
      "body",
      [] {
        std::fprintf(stderr, "from the child\n");
        return 7;
      },
      options);
  const ProcessExit exit = child.wait(30);
  EXPECT_FALSE(exit.signalled);
  EXPECT_EQ(exit.exit_code, 7);
  EXPECT_EQ(readFile(err), "from the child\n");
  std::filesystem::remove(err);
}

TEST(SubprocessForkCall, AThrowingBodyEndsWithStatusOne) {
  Subprocess child =
      Subprocess::forkCall("body", []() -> int { throw std::runtime_error("no"); }, {});
  EXPECT_EQ(child.wait(30).exit_code, 1);
}

TEST(SubprocessForkCall, TheChildHoldsNoDescriptorOfTheParent) {
  // As exec would close them: a worker must not keep the batch's files (runs.jsonl and its
  // lock) or another worker's pipes open.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int parent_fd = fds[1];
  Subprocess child = Subprocess::forkCall(
      "body", [parent_fd] { return ::fcntl(parent_fd, F_GETFD) == -1 ? 0 : 1; }, {});
  EXPECT_EQ(child.wait(30).exit_code, 0);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(SubprocessForkCall, TerminateEndsItsWholeGroup) {
  SubprocessOptions options;
  options.own_process_group = true;
  Subprocess child = Subprocess::forkCall(
      "body",
      [] {
        ::pause();
        return 0;
      },
      options);
  child.terminate();
  const ProcessExit exit = child.wait(30);
  EXPECT_TRUE(exit.signalled);
  EXPECT_EQ(exit.signal, SIGTERM);
}

TEST(Subprocess, ReportsTheExitCode) {
  EXPECT_TRUE(Subprocess::spawn({"true"}).wait().succeeded());
  const ProcessExit exit = Subprocess::spawn({"sh", "-c", "exit 3"}).wait();
  EXPECT_FALSE(exit.signalled);
  EXPECT_EQ(exit.exit_code, 3);
  EXPECT_FALSE(exit.succeeded());
  EXPECT_EQ(exit.describe(), "exit status 3");
}

TEST(Subprocess, ReportsTheSignalThatEndedIt) {
  Subprocess child = Subprocess::spawn({"sleep", "30"});
  child.terminate();
  const ProcessExit exit = child.wait();
  EXPECT_TRUE(exit.signalled);
  EXPECT_EQ(exit.signal, SIGTERM);
}

TEST(Subprocess, TimeoutKillsTheChild) {
  Subprocess child = Subprocess::spawn({"sleep", "30"});
  const ProcessExit exit = child.wait(0.2);
  EXPECT_TRUE(exit.timed_out);
  EXPECT_TRUE(exit.signalled);
  EXPECT_EQ(exit.signal, SIGKILL);
  EXPECT_FALSE(child.running());
}

TEST(Subprocess, ChildThatEndsInTimeIsNotTimedOut) {
  const ProcessExit exit = Subprocess::spawn({"sh", "-c", "exit 4"}).wait(600);
  EXPECT_FALSE(exit.timed_out);
  EXPECT_EQ(exit.exit_code, 4);
}

TEST(Subprocess, MissingProgramIsAnErrorNamingIt) {
  try {
    Subprocess::spawn({"standoff-no-such-program-xyz", "--help"});
    FAIL() << "no error";
  } catch (const SubprocessError& e) {
    EXPECT_NE(std::string(e.what()).find("standoff-no-such-program-xyz"), std::string::npos)
        << e.what();
  }
  try {
    Subprocess::spawn({"/nonexistent-dir/prog"});
    FAIL() << "no error";
  } catch (const SubprocessError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/prog"), std::string::npos) << e.what();
  }
}

TEST(Subprocess, ProgramThatCannotBeExecutedIsAnErrorNamingIt) {
  // Executable bit, but not a format the kernel runs: exec fails in the child, after fork.
  const std::string path = tempPath("not-a-program");
  std::ofstream(path) << "\x01\x02\x03 garbage";
  std::filesystem::permissions(path, std::filesystem::perms::owner_all);
  try {
    Subprocess::spawn({path});
    FAIL() << "no error";
  } catch (const SubprocessError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be started"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Subprocess, UnwritableOutputFileIsAnErrorNamingIt) {
  SubprocessOptions options;
  options.stderr_to = OutputTarget::file("/nonexistent-dir/log.txt");
  try {
    Subprocess::spawn({"true"}, options);
    FAIL() << "no error";
  } catch (const SubprocessError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/log.txt"), std::string::npos)
        << e.what();
  }
}

TEST(Subprocess, CapturesStdoutAndStderrTogether) {
  const CapturedRun run = runCapturingOutput({"sh", "-c", "echo out; echo err >&2; exit 5"});
  EXPECT_EQ(run.exit.exit_code, 5);
  EXPECT_EQ(run.output, "out\nerr\n");
}

TEST(Subprocess, CaptureKeepsOnlyTheTail) {
  const CapturedRun run = runCapturingOutput({"sh", "-c", "seq 1 100000"}, 12);
  EXPECT_TRUE(run.exit.succeeded());
  EXPECT_EQ(run.output, "9999\n100000\n");
}

TEST(Subprocess, ArgumentsReachTheProgramUnparsed) {
  // No shell in between: quotes, spaces and $ stay what they are.
  const std::string odd = "it's a $HOME; `x` \"y\"";
  const CapturedRun run = runCapturingOutput({"printf", "%s", odd});
  EXPECT_EQ(run.output, odd);
}

TEST(Subprocess, StdinIsDevNullByDefault) {
  const CapturedRun run = runCapturingOutput({"sh", "-c", "cat; echo done"});
  EXPECT_EQ(run.output, "done\n");
}

TEST(Subprocess, OutputGoesToTheNamedFile) {
  const std::string log = tempPath("log.txt");
  SubprocessOptions options;
  options.stdout_to = OutputTarget::file(log);
  options.stderr_to = OutputTarget::sameAsStdout();
  EXPECT_TRUE(Subprocess::spawn({"sh", "-c", "echo a; echo b >&2"}, options).wait().succeeded());
  EXPECT_EQ(readFile(log), "a\nb\n");
  std::filesystem::remove(log);
}

TEST(Subprocess, InputPipeFeedsTheChild) {
  const std::string out = tempPath("copy.txt");
  SubprocessOptions options;
  options.input_pipe = true;
  options.stdout_to = OutputTarget::file(out);
  Subprocess child = Subprocess::spawn({"cat"}, options);
  const std::string text(100000, 'x');
  EXPECT_TRUE(child.writeInput(text.data(), text.size()));
  child.closeInput();
  EXPECT_TRUE(child.wait().succeeded());
  EXPECT_EQ(readFile(out), text);
  std::filesystem::remove(out);
}

TEST(Subprocess, ChildThatClosesItsStdinEarlyIsAnErrorNotSigpipe) {
  // SIGPIPE keeps its default disposition here: a write raising it would kill the test.
  SubprocessOptions options;
  options.input_pipe = true;
  Subprocess child = Subprocess::spawn({"sh", "-c", "exec 0<&-; sleep 0.05"}, options);
  const std::string block(1 << 20, 'x');
  std::string error;
  bool accepted = true;
  for (int i = 0; i < 64 && accepted; ++i)
    accepted = child.writeInput(block.data(), block.size(), &error);
  EXPECT_FALSE(accepted);
  EXPECT_FALSE(error.empty());
  EXPECT_TRUE(child.wait().succeeded());
}

TEST(Subprocess, OwnProcessGroupIsSignalledWhole) {
  // The shell's child (sleep) is in the group too: terminate() must end both, so that the
  // capture pipe they share closes and readOutput() returns.
  SubprocessOptions options;
  options.own_process_group = true;
  options.stdout_to = OutputTarget::capture();
  Subprocess child = Subprocess::spawn({"sh", "-c", "sleep 30; echo never"}, options);
  child.terminate();
  EXPECT_EQ(child.readOutput(), "");
  EXPECT_TRUE(child.wait().signalled);
}

TEST(Subprocess, DestructorKillsAndReapsARunningChild) {
  pid_t pid;
  {
    Subprocess child = Subprocess::spawn({"sleep", "30"});
    pid = child.pid();
    ASSERT_GT(pid, 0);
  }
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process (not even a zombie)
}

TEST(Subprocess, PollIsNonBlocking) {
  Subprocess child = Subprocess::spawn({"sleep", "30"});
  EXPECT_FALSE(child.poll().has_value());
  child.kill();
  const ProcessExit exit = child.wait();
  EXPECT_EQ(exit.signal, SIGKILL);
}

TEST(FindOnPath, FindsAProgramAndRejectsAMissingOne) {
  EXPECT_FALSE(findOnPath("sh").empty());
  EXPECT_EQ(findOnPath("standoff-no-such-program-xyz"), "");
  EXPECT_EQ(findOnPath("/nonexistent-dir/prog"), "");
}

}  // namespace
}  // namespace standoff::common
