#include "common/subprocess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "common/stopwatch.h"

namespace standoff::common {
namespace {

// What the child reports through the error pipe when it cannot reach exec.
enum class ChildStage : int { Exec = 1, OpenStdin, OpenStdout, OpenStderr, ParentGone };
struct ChildFailure {
  ChildStage stage;
  int error;
};

// Everything the child needs, prepared before fork (the child must not allocate).
struct ChildPlan {
  const char* program = nullptr;
  char* const* argv = nullptr;
  const std::function<int()>* body = nullptr;  // forkCall: run this instead of program
  const SubprocessOptions* options = nullptr;
  int input_fd = -1;    // child's end of the input socket, or -1
  int capture_fd = -1;  // write end of the capture pipe, or -1
  int error_fd = -1;    // write end of the error pipe (close-on-exec)
  pid_t parent = 0;
};

void closeQuietly(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// dup2 that also works when fd already is `target` (dup2 would then keep close-on-exec set).
bool moveTo(int fd, int target) {
  if (fd == target) return ::fcntl(fd, F_SETFD, 0) == 0;
  return ::dup2(fd, target) >= 0;
}

[[noreturn]] void failChild(const ChildPlan& plan, ChildStage stage) {
  const ChildFailure failure{stage, errno};
  (void)!::write(plan.error_fd, &failure, sizeof failure);
  ::_exit(127);
}

// Opens the target of one output stream onto `target_fd`; false when it cannot.
bool redirectOutput(const OutputTarget& to, int target_fd, int capture_fd) {
  switch (to.kind) {
    case OutputTarget::Kind::Inherit:
      return true;
    case OutputTarget::Kind::Null: {
      const int fd = ::open("/dev/null", O_WRONLY);
      return fd >= 0 && moveTo(fd, target_fd);
    }
    case OutputTarget::Kind::File: {
      const int fd = ::open(to.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      return fd >= 0 && moveTo(fd, target_fd);
    }
    case OutputTarget::Kind::Capture:
      return moveTo(capture_fd, target_fd);
    case OutputTarget::Kind::SameAsStdout:
      return moveTo(STDOUT_FILENO, target_fd);
  }
  return false;
}

// Only async-signal-safe calls from here to exec (fork in a threaded process).
[[noreturn]] void execChild(const ChildPlan& plan) {
  const SubprocessOptions& o = *plan.options;
  if (o.own_process_group) ::setpgid(0, 0);
  if (o.die_with_parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != plan.parent) {  // the parent died before prctl took effect
      errno = 0;
      failChild(plan, ChildStage::ParentGone);
    }
  }
  // The parent's signal choices (SIGPIPE ignored, Ctrl-C handled) are not the child's: ignored
  // dispositions and the mask would survive exec.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  for (int sig : {SIGPIPE, SIGINT, SIGTERM}) ::sigaction(sig, &dfl, nullptr);
  sigset_t none;
  ::sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);

  const int in = plan.input_fd >= 0 ? plan.input_fd : ::open("/dev/null", O_RDONLY);
  if (in < 0 || !moveTo(in, STDIN_FILENO)) failChild(plan, ChildStage::OpenStdin);
  if (!redirectOutput(o.stdout_to, STDOUT_FILENO, plan.capture_fd))
    failChild(plan, ChildStage::OpenStdout);
  if (!redirectOutput(o.stderr_to, STDERR_FILENO, plan.capture_fd))
    failChild(plan, ChildStage::OpenStderr);
  if (plan.body) {
    // What exec would have closed (close-on-exec), closed by hand; this also closes the error
    // pipe, which tells the parent the child started.
    ::close_range(3, ~0U, 0);
    int status = 1;
    try {
      status = (*plan.body)();
    } catch (...) {
    }
    std::fflush(nullptr);
    ::_exit(status);
  }
  ::execv(plan.program, plan.argv);
  failChild(plan, ChildStage::Exec);
}

std::string failureText(const std::string& name, const SubprocessOptions& o,
                        const ChildFailure& f) {
  const std::string why = std::strerror(f.error);
  switch (f.stage) {
    case ChildStage::OpenStdin:
      return name + ": cannot be started (stdin: " + why + ")";
    case ChildStage::OpenStdout:
      return name + ": cannot be started (its output " +
             (o.stdout_to.path.empty() ? std::string("/dev/null") : o.stdout_to.path) + ": " + why +
             ")";
    case ChildStage::OpenStderr:
      return name + ": cannot be started (its error output " +
             (o.stderr_to.path.empty() ? std::string("/dev/null") : o.stderr_to.path) + ": " + why +
             ")";
    case ChildStage::ParentGone:
      return name + ": cannot be started (the parent process ended)";
    case ChildStage::Exec:
      break;
  }
  return name + ": cannot be started: " + why;
}

bool isExecutable(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// The output choices no child can have, refused before anything is started.
void checkOutputs(const std::string& name, const SubprocessOptions& options) {
  if (options.stdout_to.kind == OutputTarget::Kind::SameAsStdout)
    throw SubprocessError(name + ": stdout cannot be sent to itself");
  if (options.stdout_to.kind == OutputTarget::Kind::Capture &&
      options.stderr_to.kind == OutputTarget::Kind::Capture)
    throw SubprocessError(name + ": only one of stdout and stderr can be captured");
}

void sleepSeconds(double s) {
  timespec ts{static_cast<time_t>(s), static_cast<long>((s - static_cast<time_t>(s)) * 1e9)};
  ::nanosleep(&ts, nullptr);
}

}  // namespace

std::string ProcessExit::describe() const {
  if (timed_out) return "killed after its time limit";
  if (signalled) return "killed by signal " + std::to_string(signal);
  return "exit status " + std::to_string(exit_code);
}

Subprocess Subprocess::spawn(const std::vector<std::string>& argv,
                             const SubprocessOptions& options) {
  if (argv.empty()) throw SubprocessError("cannot start a program: empty command line");
  const std::string& name = argv.front();
  checkOutputs(name, options);
  const std::string program = findOnPath(name);
  if (program.empty())
    throw SubprocessError(
        name + ": cannot be started: " +
        (name.find('/') == std::string::npos ? "not found on PATH" : "no such executable file"));

  std::vector<char*> c_argv;
  for (const std::string& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  c_argv.push_back(nullptr);
  return start(name, program.c_str(), c_argv.data(), nullptr, options);
}

Subprocess Subprocess::forkCall(const std::string& name, const std::function<int()>& body,
                                const SubprocessOptions& options) {
  checkOutputs(name, options);
  // Buffered output would be written twice, by the parent and by the child.
  std::fflush(nullptr);
  return start(name, nullptr, nullptr, &body, options);
}

Subprocess Subprocess::start(const std::string& name, const char* program, char* const* argv,
                             const std::function<int()>* body, const SubprocessOptions& options) {
  int input[2] = {-1, -1}, capture[2] = {-1, -1}, errors[2] = {-1, -1};
  auto closeAll = [&] {
    for (int* fds : {input, capture, errors}) {
      closeQuietly(fds[0]);
      closeQuietly(fds[1]);
    }
  };
  const bool capturing = options.stdout_to.kind == OutputTarget::Kind::Capture ||
                         options.stderr_to.kind == OutputTarget::Kind::Capture;
  if ((options.input_pipe && ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, input) != 0) ||
      (capturing && ::pipe2(capture, O_CLOEXEC) != 0) || ::pipe2(errors, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    closeAll();
    throw SubprocessError(name + ": cannot be started: " + why);
  }
  ChildPlan plan;
  plan.program = program;
  plan.argv = argv;
  plan.body = body;
  plan.options = &options;
  plan.input_fd = input[1];
  plan.capture_fd = capture[1];
  plan.error_fd = errors[1];
  plan.parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = std::strerror(errno);
    closeAll();
    throw SubprocessError(name + ": cannot be started: fork: " + why);
  }
  if (pid == 0) execChild(plan);
  // Set the group from both sides too, so that a signal sent right after spawn cannot race the
  // child's own setpgid.
  if (options.own_process_group) ::setpgid(pid, pid);
  closeQuietly(input[1]);
  closeQuietly(capture[1]);
  closeQuietly(errors[1]);

  // EOF: exec succeeded (the pipe closed on exec). A record: the child failed before exec.
  ChildFailure failure{};
  ssize_t n;
  do {
    n = ::read(errors[0], &failure, sizeof failure);
  } while (n < 0 && errno == EINTR);
  closeQuietly(errors[0]);
  if (n == static_cast<ssize_t>(sizeof failure)) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    closeAll();
    throw SubprocessError(failureText(name, options, failure));
  }

  Subprocess child;
  child.pid_ = pid;
  child.group_ = options.own_process_group;
  child.input_fd_ = input[0];
  child.output_fd_ = capture[0];
  return child;
}

Subprocess::Subprocess(Subprocess&& other) noexcept { *this = std::move(other); }

Subprocess& Subprocess::operator=(Subprocess&& other) noexcept {
  if (this != &other) {
    release();
    pid_ = other.pid_;
    group_ = other.group_;
    input_fd_ = other.input_fd_;
    output_fd_ = other.output_fd_;
    other.pid_ = -1;
    other.input_fd_ = other.output_fd_ = -1;
  }
  return *this;
}

Subprocess::~Subprocess() { release(); }

void Subprocess::release() noexcept {
  closeQuietly(input_fd_);
  closeQuietly(output_fd_);
  if (pid_ > 0) {
    kill();
    wait();
  }
}

bool Subprocess::writeInput(const void* data, size_t size, std::string* error) {
  if (input_fd_ < 0) {
    if (error) *error = "the program's input is closed";
    return false;
  }
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t sent = ::send(input_fd_, bytes, size, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      if (error)
        *error = errno == EPIPE || errno == ECONNRESET ? "the program stopped reading its input"
                                                       : std::strerror(errno);
      return false;
    }
    bytes += sent;
    size -= static_cast<size_t>(sent);
  }
  return true;
}

void Subprocess::closeInput() { closeQuietly(input_fd_); }

std::string Subprocess::readOutput(size_t max_bytes) {
  std::string out;
  if (output_fd_ < 0) return out;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(output_fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buffer, static_cast<size_t>(n));
    // Keep the tail only: a chatty program must not grow our memory without bound.
    if (out.size() > 2 * max_bytes + sizeof buffer) out.erase(0, out.size() - max_bytes);
  }
  closeQuietly(output_fd_);
  if (out.size() > max_bytes) out.erase(0, out.size() - max_bytes);
  return out;
}

std::optional<ProcessExit> Subprocess::poll() {
  if (pid_ <= 0) return std::nullopt;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return std::nullopt;
  pid_ = -1;
  ProcessExit exit;
  if (r < 0) {  // ECHILD: someone else reaped it; an abnormal end rather than a spin forever
    exit.signalled = true;
  } else if (WIFSIGNALED(status)) {
    exit.signalled = true;
    exit.signal = WTERMSIG(status);
  } else {
    exit.exit_code = WEXITSTATUS(status);
  }
  return exit;
}

ProcessExit Subprocess::wait(double timeout_s) {
  if (pid_ <= 0) return ProcessExit{true, -1, 0, false};
  if (timeout_s <= 0) {
    int status = 0;
    pid_t r;
    do {
      r = ::waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    pid_ = -1;
    if (r < 0) return ProcessExit{true, -1, 0, false};
    if (WIFSIGNALED(status)) return ProcessExit{true, -1, WTERMSIG(status), false};
    return ProcessExit{false, WEXITSTATUS(status), 0, false};
  }
  const SteadyClock::time_point start = SteadyClock::now();
  double nap = 0.001;
  while (secondsSince(start) < timeout_s) {
    if (std::optional<ProcessExit> exit = poll()) return *exit;
    sleepSeconds(nap);
    nap = std::min(nap * 2, 0.05);
  }
  if (std::optional<ProcessExit> exit = poll()) return *exit;
  kill();
  ProcessExit exit = wait();
  exit.timed_out = true;
  return exit;
}

void Subprocess::signal(int sig) const {
  if (pid_ > 0) ::kill(group_ ? -pid_ : pid_, sig);
}

void Subprocess::terminate() const { signal(SIGTERM); }

void Subprocess::kill() const { signal(SIGKILL); }

CapturedRun runCapturingOutput(const std::vector<std::string>& argv, size_t max_bytes) {
  SubprocessOptions options;
  options.stdout_to = OutputTarget::capture();
  options.stderr_to = OutputTarget::sameAsStdout();
  Subprocess child = Subprocess::spawn(argv, options);
  CapturedRun run;
  run.output = child.readOutput(max_bytes);
  run.exit = child.wait();
  return run;
}

std::string findOnPath(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return isExecutable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (isExecutable(candidate)) return candidate;
  }
  return "";
}

std::string currentExecutablePath() {
  char buffer[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw SubprocessError("cannot find the running executable (/proc/self/exe)");
  return std::string(buffer, static_cast<size_t>(n));
}

}  // namespace standoff::common
