#pragma once
// Child processes: the one launcher of every program standoff starts (netconvert, ffmpeg, python,
// the batch's `standoff run` workers). An argv, never a shell, so no argument is ever parsed
// twice. The program is looked up on PATH by the parent before fork and an exec failure is
// reported back through a close-on-exec pipe, so a missing program is an error naming it (not an
// exit status 127 to be decoded). Between fork and exec the child makes only async-signal-safe
// calls. Writing to the child never raises SIGPIPE (the input is a socket written with
// MSG_NOSIGNAL), so a library need not change the process's signal dispositions.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace standoff::common {

// The program could not be started (not found, not executable, fork failed, an output file
// could not be opened). The message names the program (and the file).
struct SubprocessError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How a child ended.
struct ProcessExit {
  bool signalled = false;
  int exit_code = -1;      // when !signalled
  int signal = 0;          // when signalled
  bool timed_out = false;  // wait(timeout_s) killed it
  bool succeeded() const { return !signalled && exit_code == 0; }
  // "exit status 3", "killed by signal 9"
  std::string describe() const;
};

// Where one of the child's output streams goes.
struct OutputTarget {
  enum class Kind { Inherit, Null, File, Capture, SameAsStdout };
  Kind kind = Kind::Inherit;
  std::string path;  // Kind::File: created or truncated

  static OutputTarget inherit() { return {Kind::Inherit, {}}; }
  static OutputTarget null() { return {Kind::Null, {}}; }
  static OutputTarget file(const std::string& path) { return {Kind::File, path}; }
  // Read by Subprocess::readOutput(); at most one of stdout and stderr may be captured.
  static OutputTarget capture() { return {Kind::Capture, {}}; }
  static OutputTarget sameAsStdout() { return {Kind::SameAsStdout, {}}; }  // stderr only
};

struct SubprocessOptions {
  bool input_pipe = false;  // true: stdin is fed by writeInput(); false: stdin is /dev/null
  OutputTarget stdout_to = OutputTarget::null();
  OutputTarget stderr_to = OutputTarget::inherit();
  // The child leads its own process group (a terminal's Ctrl-C then reaches only us, and
  // terminate()/kill() reach the child's own children too).
  bool own_process_group = false;
  // The kernel kills the child when this process dies (PR_SET_PDEATHSIG), even by SIGKILL.
  bool die_with_parent = false;
};

class Subprocess {
 public:
  // Starts argv[0] (looked up on PATH unless it holds a '/') with argv. Throws SubprocessError.
  static Subprocess spawn(const std::vector<std::string>& argv,
                          const SubprocessOptions& options = {});
  // Forks and runs body() in the child instead of a program, with the same options (stdin,
  // redirections, process group, death with the parent, default signal dispositions); the
  // child then ends with body's return value (1 when it throws) without running this process's
  // exit handlers, and holds no descriptor of the parent beyond stdin, stdout and stderr. It
  // saves a program's start-up (standoff's dynamic libraries take ~0.2 s to load) where the
  // child would only exec this same program. Only from a single-threaded process: the child
  // runs ordinary code, so no other thread may hold a lock at fork. `name` names the child in
  // errors. Throws SubprocessError.
  static Subprocess forkCall(const std::string& name, const std::function<int()>& body,
                             const SubprocessOptions& options = {});

  Subprocess() = default;
  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&& other) noexcept;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;
  // A child still running is killed and reaped: no zombie, no orphan.
  ~Subprocess();

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0; }

  // Writes all of `data` to the child's stdin (options.input_pipe). False, with `error` set, when
  // the child does not read it any more (it closed its stdin or ended).
  bool writeInput(const void* data, size_t size, std::string* error = nullptr);
  // End of input for the child. Idempotent.
  void closeInput();

  // Reads the captured stream until the child closes it; keeps the last `max_bytes`.
  std::string readOutput(size_t max_bytes = size_t{1} << 20);

  // Non-blocking: the exit once the child has ended (it is then reaped), else nullopt.
  std::optional<ProcessExit> poll();
  // Blocks until the child ends. timeout_s > 0: after that many seconds the child is killed
  // (SIGKILL) and reaped, and the exit says timed_out.
  ProcessExit wait(double timeout_s = 0);

  // SIGTERM / SIGKILL to the child (its whole group when it leads one). No-op once reaped.
  void terminate() const;
  void kill() const;

 private:
  static Subprocess start(const std::string& name, const char* program, char* const* argv,
                          const std::function<int()>* body, const SubprocessOptions& options);
  void signal(int sig) const;
  void release() noexcept;

  pid_t pid_ = -1;
  bool group_ = false;
  int input_fd_ = -1;
  int output_fd_ = -1;
};

// Runs argv to its end: stdin /dev/null, stdout and stderr captured together (their last
// `max_bytes`). Throws SubprocessError when it cannot be started.
struct CapturedRun {
  ProcessExit exit;
  std::string output;
};
CapturedRun runCapturingOutput(const std::vector<std::string>& argv,
                               size_t max_bytes = size_t{1} << 20);

// Absolute path of an executable named `name` on PATH (a name with a '/' is checked as is), or ""
// when there is none.
std::string findOnPath(const std::string& name);

// Absolute path of the running executable (/proc/self/exe). Throws SubprocessError.
std::string currentExecutablePath();

}  // namespace standoff::common
