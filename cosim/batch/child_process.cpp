#include "cosim/batch/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace standoff::batch {
namespace {

// Only async-signal-safe calls between fork and exec.
[[noreturn]] void execChild(char* const* argv, const char* stderr_path, pid_t parent) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(126);  // the batch died before prctl took effect
  // Ctrl-C handling belongs to the batch; the worker gets default dispositions back.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(SIGINT, &dfl, nullptr);
  ::sigaction(SIGTERM, &dfl, nullptr);
  sigset_t none;
  ::sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  const int null_fd = ::open("/dev/null", O_RDWR);
  const int err_fd = ::open(stderr_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(null_fd, STDOUT_FILENO);
  }
  if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
  ::execv(argv[0], argv);
  const char* reason = std::strerror(errno);  // not strictly async-safe, but we exit right after
  const char prefix[] = "standoff: cannot start the run: ";
  (void)!::write(STDERR_FILENO, prefix, sizeof prefix - 1);
  (void)!::write(STDERR_FILENO, reason, std::strlen(reason));
  (void)!::write(STDERR_FILENO, "\n", 1);
  ::_exit(127);
}

}  // namespace

ChildProcess ChildProcess::spawn(const std::vector<std::string>& argv,
                                 const std::string& stderr_path) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess::spawn: empty argv");
  std::vector<char*> c_argv;
  for (const std::string& a : argv) c_argv.push_back(const_cast<char*>(a.c_str()));
  c_argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) execChild(c_argv.data(), stderr_path.c_str(), parent);
  // Set the group from both sides so that terminate() cannot race the child's own setpgid.
  ::setpgid(pid, pid);
  return ChildProcess(pid);
}

bool ChildProcess::poll(ChildExit& exit) {
  if (pid_ <= 0) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == 0 || (r < 0 && errno == EINTR)) return false;
  if (r < 0) {  // ECHILD: nothing to reap; report as an abnormal end rather than spin forever
    exit = ChildExit{true, -1, 0};
    pid_ = -1;
    return true;
  }
  exit = WIFSIGNALED(status) ? ChildExit{true, -1, WTERMSIG(status)}
                             : ChildExit{false, WEXITSTATUS(status), 0};
  pid_ = -1;
  return true;
}

void ChildProcess::terminate() const {
  if (pid_ > 0) ::kill(-pid_, SIGTERM);
}

void ChildProcess::kill() const {
  if (pid_ > 0) ::kill(-pid_, SIGKILL);
}

std::string lastNonEmptyLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    const size_t begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) continue;
    const size_t end = line.find_last_not_of(" \t\r");
    last = line.substr(begin, end - begin + 1);
  }
  return last;
}

std::string currentExecutablePath() {
  char buffer[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot find the standoff executable (/proc/self/exe)");
  return std::string(buffer, static_cast<size_t>(n));
}

}  // namespace standoff::batch
