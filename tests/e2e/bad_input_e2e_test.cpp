// Bad input: exit 2 (or 3 for a SUMO failure), one clear line on stderr naming the culprit,
// no crash, no hang, and no summary.json left behind.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"
#include "support/loopback.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

struct Expectation {
  int exit_code;
  std::string mentions;
};

void expectRejected(const std::string& args, const Expectation& e, const std::string& out) {
  const CliResult r = runStandoff(args + " --no-progress --duration 30 --out " + out);
  EXPECT_FALSE(r.signalled) << args;
  EXPECT_EQ(r.exit_code, e.exit_code) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(e.mentions), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_NE(r.err.find("standoff: "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/summary.json")) << args;
}

class BadInput : public testing::Test {
 protected:
  void SetUp() override { dir_ = freshDir("bad"); }
  std::string file(const std::string& name, const std::string& text) {
    writeFile(dir_ + "/" + name, text);
    return dir_ + "/" + name;
  }
  std::string out() const { return dir_ + "/out"; }
  std::string dir_;
};

TEST_F(BadInput, MissingNetworkFile) {
  expectRejected("run --net " + dir_ + "/nope.net.xml", {2, "nope.net.xml"}, out());
}

TEST_F(BadInput, NetworkThatIsNotXml) {
  expectRejected("run --net " + file("garbage.net.xml", "this is not xml <<<"),
                 {2, "garbage.net.xml"}, out());
}

TEST_F(BadInput, XmlThatIsNotASumoNetwork) {
  expectRejected("run --net " + file("routes.net.xml", "<routes><vehicle id=\"a\"/></routes>"),
                 {2, "routes.net.xml"}, out());
}

TEST_F(BadInput, NetworkWithoutPassengerRoads) {
  const std::string net =
      "<net><location convBoundary=\"0,0,100,0\"/>"
      "<edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" allow=\"pedestrian\" "
      "speed=\"2\" "
      "length=\"100\" shape=\"0,0 100,0\"/></edge></net>";
  expectRejected("run --net " + file("walk.net.xml", net), {2, "passenger"}, out());
}

TEST_F(BadInput, UnknownTargetInSumocfg) {
  // A config whose routes never produce the requested vehicle.
  const std::string routes = file("r.rou.xml", "<routes/>");
  const std::string cfg = file(
      "u.sumocfg", "<configuration><input><net-file value=\"" + std::string(STANDOFF_SOURCE_DIR) +
                       "/sumo_net/default/urban.net.xml.gz\"/><route-files value=\"" + routes +
                       "\"/></input></configuration>");
  expectRejected("run --sumocfg " + cfg + " --target ghost", {2, "ghost"}, out());
}

TEST_F(BadInput, ClosedTraciPortGivesUpWithinSeconds) {
  expectRejected("run --traci 127.0.0.1:" + std::to_string(freeLoopbackPort()), {2, "--traci"},
                 out());
}

TEST_F(BadInput, SilentTraciServerGivesUpWithinSeconds) {
  // A port that accepts connections (the kernel completes them from the backlog) but never speaks.
  int port = 0;
  const int fd = listenOnLoopback(4, port);
  ASSERT_GE(fd, 0);
  expectRejected("run --traci 127.0.0.1:" + std::to_string(port), {2, "no answer"}, out());
  ::close(fd);
}

TEST_F(BadInput, MalformedTraciAddress) {
  expectRejected("run --traci localhost", {2, "--traci"}, out());
}

TEST_F(BadInput, TrajectoryWithNaN) {
  expectRejected("run --trajectory " + file("nan.csv", "t,x,y\n0,0,0\n0.5,nan,1\n1,2,2\n"),
                 {2, "nan.csv:3"}, out());
}

TEST_F(BadInput, TrajectoryWithNonMonotonicTime) {
  expectRejected("run --trajectory " + file("back.csv", "t,x,y\n0,0,0\n1,1,1\n0.5,2,2\n"),
                 {2, "back.csv:4"}, out());
}

TEST_F(BadInput, InvalidYaml) {
  expectRejected("run --config " + file("bad.yaml", "nmpc: [1, 2\n"), {2, "bad.yaml"}, out());
}

TEST_F(BadInput, UnknownScenarioKeyInFile) {
  expectRejected("run --config " + file("k.yaml", "standoff:\n  radius: 3\n"),
                 {2, "standoff.radius"}, out());
}

TEST_F(BadInput, OutOfRangeValues) {
  for (const char* set : {"nmpc.horizon=0", "standoff.rd=0", "control.Ts=0", "radar.sigma_r_m=-1",
                          "radar.sigma_phi_deg=-2", "uav.vmax=-1"}) {
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    expectRejected(std::string("run --set ") + set, {2, key}, out());
  }
}

TEST_F(BadInput, FaultOfASlotOutsideTheTeam) {
  expectRejected("run --uavs 3 --set fault.uav=3 --set fault.at_s=10", {2, "fault.uav"}, out());
}

TEST_F(BadInput, UnknownSetKey) {
  expectRejected("run --set nmpc.horizn=3", {2, "nmpc.horizn"}, out());
}

TEST_F(BadInput, NetWithSumocfgConflict) {
  expectRejected("run --net a.net.xml --sumocfg b.sumocfg", {2, "--net"}, out());
}

TEST_F(BadInput, UnknownGuidance) {
  expectRejected("run --guidance pid", {2, "--guidance"}, out());
}

TEST_F(BadInput, MalformedSizeEvenWithoutVideo) {
  expectRejected("run --size 1280x", {2, "--size"}, out());
}

TEST_F(BadInput, VideoPathUnderAFileIsRejectedBeforeSimulating) {
  const std::string file = out() + "-not-a-directory";
  { std::ofstream(file) << "x"; }
  expectRejected("run --video " + file + "/chase.mp4", {2, "--video"}, out());
}

TEST_F(BadInput, NegativeDuration) {
  const CliResult r = runStandoff("run --no-progress --duration -5 --out " + out());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
}

TEST_F(BadInput, UnknownOption) {
  const CliResult r = runStandoff("run --frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST_F(BadInput, RenderOfAMissingRun) {
  const CliResult r = runStandoff("render " + dir_ + "/no-such-run");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-run"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace standoff::test
