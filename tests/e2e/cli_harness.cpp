#include "e2e/cli_harness.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace standoff::test {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string freshDir(const std::string& name) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = testing::TempDir() + "standoff_e2e_" + std::to_string(::getpid()) + "_" +
                          (info ? std::string(info->name()) + "_" : "") + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

CliResult runStandoff(const std::string& args, const std::string& shell_prefix) {
  const std::string err_path = freshDir("stderr") + "/stderr.txt";
  const std::string cmd = shell_prefix + std::string(STANDOFF_BINARY) + " " + args +
                          " </dev/null >/dev/null 2>" + err_path;
  const int status = std::system(cmd.c_str());
  CliResult r;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  // The shell reports a signal-killed child as 128 + signal.
  r.signalled = WIFSIGNALED(status) || r.exit_code > 128;
  r.err = readFile(err_path);
  return r;
}

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readFile(path)); }

nlohmann::json withoutTiming(nlohmann::json s) {
  s.erase("timing_s");
  for (auto& [law, m] : s["guidance"].items()) {
    m.erase("solve_us_mean");
    m.erase("solve_us_p99");
  }
  return s;
}

int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

}  // namespace standoff::test
