// `standoff run --traci` against what users really start: SUMO servers with their own step length
// and network, and peers on the port that are not SUMO at all. A server that does not fit is
// refused with exit 2 and one line naming --traci; a fitting one gives a plausible chase; a
// hostile peer never crashes, hangs or bloats the process.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "record/timeseries.h"
#include "support/loopback.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

// A small grid network written by netgenerate (n x n junctions, 200 m apart).
std::string gridNet(const std::string& dir, int n) {
  const std::string path = dir + "/grid" + std::to_string(n) + ".net.xml";
  const std::string cmd = "netgenerate --grid --grid.number " + std::to_string(n) +
                          " --grid.length 200 --no-turnarounds true -o " + path +
                          " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return path;
}

// True once something listens on 127.0.0.1:port (read from /proc, so that probing does not take
// the server's only client slot).
bool listening(int port) {
  char hex[8];
  std::snprintf(hex, sizeof hex, ":%04X", port);
  std::ifstream tcp("/proc/net/tcp");
  std::string line;
  while (std::getline(tcp, line)) {
    std::istringstream fields(line);
    std::string slot, local, remote, state;
    fields >> slot >> local >> remote >> state;
    if (state == "0A" && local.size() > 5 && local.substr(local.size() - 5) == hex) return true;
  }
  return false;
}

// `sumo -n NET --remote-port P --step-length STEP`, started in `cwd`, stopped when destroyed.
class SumoServer {
 public:
  SumoServer(const std::string& net, const std::string& step, const std::string& cwd = "")
      : port_(freeLoopbackPort()) {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
      const std::string p = std::to_string(port_);
      ::execlp("sumo", "sumo", "-n", net.c_str(), "--remote-port", p.c_str(), "--num-clients", "1",
               "--step-length", step.c_str(), "--no-step-log", "true", "--no-warnings", "true",
               static_cast<char*>(nullptr));
      ::_exit(127);
    }
    for (int i = 0; i < 600 && !listening(port_); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ~SumoServer() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  int port() const { return port_; }

 private:
  int port_;
  pid_t pid_ = -1;
};

// A peer on loopback that accepts one connection and then does what `behave` says with it.
class FakePeer {
 public:
  explicit FakePeer(std::function<void(int)> behave) {
    fd_ = listenOnLoopback(4, port_);
    EXPECT_GE(fd_, 0);
    thread_ = std::thread([this, behave] {
      const int c = ::accept(fd_, nullptr, nullptr);
      if (c < 0) return;
      char request[256];
      ::recv(c, request, sizeof request, 0);  // libtraci's version request
      behave(c);
      // Hold the connection open until the test is done, as a stalled peer would.
      while (!done_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ::close(c);
    });
  }
  ~FakePeer() {
    done_ = true;
    ::shutdown(fd_, SHUT_RDWR);
    thread_.join();
    ::close(fd_);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

void sendBytes(int fd, const std::string& bytes) {
  ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

// Runs standoff under a 4 GB address-space limit, so that a gigabyte allocation fails loudly.
CliResult runBounded(const std::string& args) { return runStandoff(args, "ulimit -v 4000000; "); }

// Short chases on the small grid: the target needs only a short route, the metrics a short
// warm-up.
const std::string kSettings =
    " --no-progress --guidance lvfg --set control.warmup_s=5"
    " --set traffic.warmup_s=5 --set traffic.target_min_route_m=300";
const std::string kShort = kSettings + " --duration 20";

void expectRefused(const CliResult& r, int code, const std::vector<std::string>& mentions) {
  EXPECT_FALSE(r.signalled) << r.err;
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("--traci"), std::string::npos) << r.err;
  for (const auto& m : mentions) EXPECT_NE(r.err.find(m), std::string::npos) << m << "\n" << r.err;
  EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

// The target's fastest speed as the UAVs saw it, m/s: its displacement from one control step's
// rows to the next, over control.Ts. The rows' own times must be control.Ts apart too (a server
// stepped too far per control step shows in either).
double fastestTargetSpeed(const std::string& timeseries, double ts) {
  const auto rows = record::readTimeseries(timeseries);
  double fastest = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].t == rows[i - 1].t) continue;  // another UAV's row of the same step
    EXPECT_NEAR(rows[i].t - rows[i - 1].t, ts, 1e-6) << "row " << i;
    const double d = std::hypot(rows[i].target_x - rows[i - 1].target_x,
                                rows[i].target_y - rows[i - 1].target_y);
    fastest = std::max(fastest, d / ts);
  }
  return fastest;
}

class Traci : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = freshDir("traci");
    net_ = gridNet(dir_, 4);
  }
  std::string out(const std::string& name = "out") const { return dir_ + "/" + name; }
  std::string dir_;
  std::string net_;
};

TEST_F(Traci, ServerStepThatDoesNotDivideTsIsRefused) {
  const SumoServer server(net_, "1");
  const CliResult r = runBounded("run --traci " + server.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"step length 1 s", "control.Ts = 0.5 s"});
  EXPECT_FALSE(fs::exists(out() + "/summary.json"));
}

TEST_F(Traci, ServerStepOfPointTwoIsRefusedForTsOfPointFive) {
  const SumoServer server(net_, "0.2");
  const CliResult r = runBounded("run --traci " + server.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"step length 0.2 s", "control.Ts = 0.5 s"});
}

TEST_F(Traci, ServerAtOneSecondWithTsOfOneChasesAtTheServersPace) {
  const SumoServer server(net_, "1");
  const CliResult r =
      runBounded("run --traci " + server.address() + kShort + " --set control.Ts=1 --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The grid's roads allow 13.9 m/s; ten server steps per control step would show ~140 m/s.
  EXPECT_LT(fastestTargetSpeed(out() + "/timeseries.csv", 1), 20);
  const auto summary = readJson(out() + "/summary.json");
  EXPECT_LT(summary["target"]["mean_speed_mps"].get<double>(), 20);
  EXPECT_GT(summary["target"]["route_length_m"].get<double>(), 0);
  EXPECT_LT(summary["target"]["route_length_m"].get<double>(), 20 * 20);
  EXPECT_NE(readFile(out() + "/sumo/run.sumocfg").find("<step-length value=\"1\"/>"),
            std::string::npos);
}

TEST_F(Traci, ServerAtAQuarterSecondNamesTheServersNetwork) {
  const SumoServer server(net_, "0.25");
  const CliResult r = runBounded("run --traci " + server.address() + kShort + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string net = fs::absolute(net_).lexically_normal().string();
  const auto summary = readJson(out() + "/summary.json");
  EXPECT_EQ(summary["network"]["path"], net);
  EXPECT_GT(summary["network"]["edges"].get<int>(), 0);
  EXPECT_LT(fastestTargetSpeed(out() + "/timeseries.csv", 0.5), 20);
  const std::string cfg = readFile(out() + "/sumo/run.sumocfg");
  EXPECT_NE(cfg.find("<net-file value=\"" + net + "\"/>"), std::string::npos) << cfg;
  EXPECT_NE(cfg.find("<step-length value=\"0.25\"/>"), std::string::npos) << cfg;
}

TEST_F(Traci, NetOfAnotherNetworkIsRefused) {
  const std::string other = gridNet(dir_, 3);
  const SumoServer server(net_, "0.1");
  const CliResult r = runBounded("run --traci " + server.address() + " --net " + other + kShort +
                                 " --out " + out());
  expectRefused(r, 2, {"grid3.net.xml", "grid4.net.xml"});
}

TEST_F(Traci, NetOfTheServersNetworkIsAccepted) {
  const SumoServer server(net_, "0.1");
  const CliResult r =
      runBounded("run --traci " + server.address() + " --net " + net_ + kShort + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(out() + "/summary.json")["network"]["path"], net_);
}

TEST_F(Traci, TheServersFixedTimeLightsReachTheRoadTracker) {
  // The 4 x 4 grid with a traffic light at every junction: libtraci reads their programs as
  // libsumo does.
  const std::string lit = dir_ + "/lit.net.xml";
  const std::string cmd =
      "netgenerate --grid --grid.number 4 --grid.length 200 "
      "--no-turnarounds true --default-junction-type traffic_light -o " +
      lit + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const SumoServer server(lit, "0.1");
  const CliResult r = runBounded("run --traci " + server.address() + kShort + " --out " + out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(readJson(out() + "/summary.json")["tracking_signals"].get<int>(), 0);
}

TEST_F(Traci, ServerNetworkRelativeToAnotherDirectoryNeedsNet) {
  // The server was given a path relative to its own working directory, which is not ours.
  const SumoServer server("grid4.net.xml", "0.1", dir_);
  const CliResult r = runBounded("run --traci " + server.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"grid4.net.xml", "--net"});
}

TEST_F(Traci, CheckDoesNotConnect) {
  // --check validates the address and a given --net only: it takes no client slot on a server.
  const CliResult r =
      runBounded("run --check --traci 127.0.0.1:" + std::to_string(freeLoopbackPort()) + kShort +
                 " --out " + out());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Traci, PeerSendingAZeroLengthMessageIsNotASumoServer) {
  const FakePeer peer([](int c) { sendBytes(c, std::string(4, '\0')); });
  const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"not a SUMO server", "zero-length"});
}

TEST_F(Traci, PeerAnnouncingAHugeMessageIsRefusedWithoutAllocatingIt) {
  const FakePeer peer([](int c) { sendBytes(c, std::string("\x7f\xff\xff\xff", 4)); });
  const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"not a SUMO server", "2147483647 bytes"});
}

TEST_F(Traci, PeerSendingRandomBytesIsRefused) {
  const FakePeer peer([](int c) {
    std::mt19937 rng(14);
    std::string noise(4096, '\0');
    for (char& ch : noise) ch = static_cast<char>(rng());
    sendBytes(c, noise);
    ::shutdown(c, SHUT_WR);
  });
  const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
  expectRefused(r, 2, {peer.address()});
}

TEST_F(Traci, PeerSendingRandomBytesInAPlausibleFrameIsRefused) {
  // The length prefix passes the relay's check; libtraci must reject the content, not crash.
  for (const unsigned seed : {1u, 2u, 3u}) {
    const FakePeer peer([seed](int c) {
      std::mt19937 rng(seed);
      std::string frame("\0\0\0\x64", 4);
      for (int i = 0; i < 96; ++i) frame += static_cast<char>(rng());
      sendBytes(c, frame);
    });
    const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
    expectRefused(r, 2, {"not a SUMO server"});
  }
}

TEST_F(Traci, PeerAnsweringWithAnotherProgramsVersionIsRefused) {
  // A well-formed TraCI answer to getVersion, from something that is not SUMO.
  const FakePeer peer([](int c) {
    const std::string name = "FAKE 1.0";
    std::string m;
    auto int32 = [&m](uint32_t v) {
      for (int s = 24; s >= 0; s -= 8) m += static_cast<char>((v >> s) & 0xff);
    };
    int32(4 + 7 + 10 + static_cast<uint32_t>(name.size()));
    m += std::string("\x07\x00\x00", 3);  // status of command 0x00: OK, empty description
    int32(0);
    m += static_cast<char>(10 + name.size());
    m += '\0';
    int32(20);
    int32(static_cast<uint32_t>(name.size()));
    m += name;
    sendBytes(c, m);
  });
  const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"not a SUMO server", "FAKE 1.0"});
}

TEST_F(Traci, PeerThatAcceptsAndNeverAnswersIsRefusedAfterTheTimeout) {
  const FakePeer peer([](int) {});
  const CliResult r = runBounded("run --traci " + peer.address() + kShort + " --out " + out());
  expectRefused(r, 2, {"no answer"});
}

// A SUMO server that dies mid-run, played by a proxy in front of a real server that cuts the
// connection once it has passed on `cut_after` bytes of the server's answers; or, with
// `go_silent`, keeps both connections open and simply stops passing anything on (a server that
// hangs: stopped with SIGSTOP, deadlocked, or behind a dead network link).
class DyingServer {
 public:
  DyingServer(int real_port, size_t cut_after, bool go_silent = false)
      : peer_([real_port, cut_after, go_silent](int c) {
          const int s = ::socket(AF_INET, SOCK_STREAM, 0);
          sockaddr_in addr{};
          addr.sin_family = AF_INET;
          addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
          addr.sin_port = htons(static_cast<uint16_t>(real_port));
          if (::connect(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return;
          // FakePeer has consumed the version request; ask it again on the client's behalf.
          sendBytes(s, std::string("\0\0\0\x06\x02\0", 6));
          size_t passed = 0;
          char buffer[4096];
          pollfd p[2] = {{c, POLLIN, 0}, {s, POLLIN, 0}};
          while (passed<cut_after&& ::poll(p, 2, -1)> 0) {
            if (p[0].revents) {
              const ssize_t n = ::recv(c, buffer, sizeof buffer, 0);
              if (n <= 0) break;
              sendBytes(s, std::string(buffer, static_cast<size_t>(n)));
            }
            if (p[1].revents) {
              const ssize_t n = ::recv(s, buffer, sizeof buffer, 0);
              if (n <= 0) break;
              sendBytes(c, std::string(buffer, static_cast<size_t>(n)));
              passed += static_cast<size_t>(n);
            }
          }
          // Silent: swallow the client's requests, answer nothing, until the client hangs up.
          while (go_silent && ::recv(c, buffer, sizeof buffer, 0) > 0) {
          }
          ::shutdown(c, SHUT_RDWR);
          ::close(s);
        }) {}
  std::string address() const { return peer_.address(); }

 private:
  FakePeer peer_;
};

TEST_F(Traci, ServerThatDiesMidRunIsASimulationFailure) {
  const SumoServer server(net_, "0.1");
  const DyingServer dying(server.port(), 200000);
  const CliResult r =
      runBounded("run --traci " + dying.address() + kSettings + " --duration 600 --out " + out());
  expectRefused(r, 3, {dying.address(), "closed the connection"});
  EXPECT_FALSE(fs::exists(out() + "/summary.json"));
}

// After the handshake and a few steps the server stops answering but keeps the connection open:
// without a per-answer limit the run waited forever.
TEST_F(Traci, ServerThatGoesSilentMidRunFailsAfterTraciTimeout) {
  const SumoServer server(net_, "0.1");
  const DyingServer silent(server.port(), 200000, /*go_silent=*/true);
  const CliResult r = runBounded("run --traci " + silent.address() + kSettings +
                                 " --duration 600 --traci-timeout 1 --out " + out());
  expectRefused(r, 3, {silent.address(), "no answer within 1 s", "--traci-timeout"});
  EXPECT_FALSE(fs::exists(out() + "/summary.json"));
}

TEST_F(Traci, TraciTimeoutMustBeAFiniteNonNegativeNumber) {
  for (const char* bad : {"-1", "nan", "inf", "1e300"}) {
    const CliResult r = runStandoff("run --check --traci 127.0.0.1:1 --traci-timeout " +
                                    std::string(bad) + " --out " + out());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--traci-timeout"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace standoff::test
