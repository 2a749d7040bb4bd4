#pragma once
// One `standoff run` worker process. libsumo holds one simulation per process, so every run is
// its own process (fork + exec of our own binary), never a thread.
#include <sys/types.h>

#include <string>
#include <vector>

namespace standoff::batch {

struct ChildExit {
  bool signalled = false;
  int exit_code = -1;  // when !signalled
  int signal = 0;      // when signalled
};

class ChildProcess {
 public:
  // Starts argv[0] with argv, stdout to /dev/null and stderr to `stderr_path`. The child runs in
  // its own process group (a terminal's Ctrl-C reaches only the batch, which then stops the
  // workers itself) and is killed by the kernel if the batch dies (PR_SET_PDEATHSIG), so a
  // SIGKILL'ed batch leaves no orphan simulations behind. Throws std::runtime_error when fork
  // fails; an exec failure shows up as exit status 127 with the reason in the stderr file.
  static ChildProcess spawn(const std::vector<std::string>& argv, const std::string& stderr_path);

  pid_t pid() const { return pid_; }
  // Non-blocking: true (and `exit` filled) once the child has ended and been reaped.
  bool poll(ChildExit& exit);
  // Sends SIGTERM (or SIGKILL) to the child's process group.
  void terminate() const;
  void kill() const;

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_ = -1;
};

// The last non-empty line of a text file (trimmed), or "" when there is none.
std::string lastNonEmptyLine(const std::string& path);

// Absolute path of the running executable (/proc/self/exe).
std::string currentExecutablePath();

}  // namespace standoff::batch
