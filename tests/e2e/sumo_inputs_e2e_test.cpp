// SUMO's own inputs as SUMO users have them (issue 14): networks whose lane 0 is a sidewalk,
// .sumocfg files written the ways SUMO accepts, --target given a flow's id or a vehicle that
// never departs. Every network and file is made here (netgenerate, small XML files).
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "e2e/cli_harness.h"

namespace standoff::test {
namespace {
namespace fs = std::filesystem;

constexpr const char* kQuick =
    "run --no-progress --guidance lvfg --duration 20 --set control.warmup_s=5 ";

// A 4x4 grid with sidewalks guessed, as SUMO's OSM import writes city streets: on every road
// lane 0 admits pedestrians only, lane 1 the cars.
const std::string& sidewalkNet() {
  static const std::string path = [] {
    const std::string dir = freshDir("sidewalk_net");
    const std::string net = dir + "/side.net.xml";
    const std::string cmd =
        "netgenerate --grid --grid.number 4 --grid.length 200 "
        "--sidewalks.guess true --no-turnarounds true -o " +
        net + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    return net;
  }();
  return path;
}

// A user's scenario next to the sidewalk net: a vType in an additional file, a route file using
// it, a flow running all day, and a vehicle whose route SUMO must drop.
struct UserScenario {
  std::string dir;
  std::string file(const std::string& name) const { return dir + "/" + name; }
};

UserScenario userScenario(const std::string& name) {
  UserScenario u{freshDir(name)};
  fs::copy_file(sidewalkNet(), u.file("side.net.xml"));
  writeFile(u.file("types.add.xml"),
            "<additional><vType id=\"sedan\" length=\"5\" maxSpeed=\"12\"/></additional>\n");
  writeFile(u.file("cars.rou.xml"),
            "<routes>\n"
            "  <vehicle id=\"car\" type=\"sedan\" depart=\"3\" departLane=\"best\">\n"
            "    <route edges=\"A0A1 A1A2 A2A3 A3B3 B3C3 C3D3\"/></vehicle>\n"
            "  <vehicle id=\"ghost\" depart=\"2\"><route edges=\"A0A1 D3D2\"/></vehicle>\n"
            "  <flow id=\"F\" type=\"sedan\" begin=\"4\" end=\"86400\" period=\"30\" from=\"B0B1\" "
            "to=\"B2B3\" departLane=\"best\"/>\n"
            "</routes>\n");
  return u;
}

TEST(SumoInputs, SidewalkNetworkEverySeedFindsARandomRoute) {
  for (int seed = 1; seed <= 4; ++seed) {
    const std::string out = freshDir("side_" + std::to_string(seed));
    const CliResult r = runStandoff(
        std::string(kQuick) + "--net " + sidewalkNet() + " --seed " + std::to_string(seed) +
        " --set traffic.warmup_s=10 --set traffic.target_min_route_m=400"
        " --out " +
        out);
    EXPECT_EQ(r.exit_code, 0) << "seed " << seed << ": " << r.err;
  }
}

TEST(SumoInputs, SumoStyleConfigWithAnyRootUngroupedOptionsAndSynonymsRuns) {
  const UserScenario u = userScenario("anyroot");
  writeFile(u.file("user.sumocfg"),
            "<sumoConfiguration>\n  <net value=\"side.net.xml\"/>\n"
            "  <additional value=\"types.add.xml\"/>\n  <r value=\"cars.rou.xml\"/>\n"
            "</sumoConfiguration>\n");
  const CliResult r = runStandoff(std::string(kQuick) + "--sumocfg " + u.file("user.sumocfg") +
                                  " --target car --out " + u.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(u.file("out/summary.json"))["target"]["id"], "car");
}

TEST(SumoInputs, FlowTargetFollowsTheFlowsFirstVehicleAndSaysSo) {
  const UserScenario u = userScenario("flow");
  writeFile(u.file("user.sumocfg"),
            "<configuration><input><net-file value=\"side.net.xml\"/>"
            "<additional-files value=\"types.add.xml\"/><route-files value=\"cars.rou.xml\"/>"
            "</input></configuration>\n");
  const CliResult r = runStandoff(std::string(kQuick) + "--sumocfg " + u.file("user.sumocfg") +
                                  " --target F --out " + u.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(u.file("out/summary.json"))["target"]["id"], "F.0");
  EXPECT_NE(r.err.find("--target F is a flow"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("F.0"), std::string::npos) << r.err;
}

// `standoff run --traci` against a SUMO server that runs the user's routes: standoff cannot read
// them, so a flow's id is recognised by its first vehicle when that departs.
CliResult runAgainstServer(const UserScenario& u, const std::string& args) {
  const int port = freeLoopbackPort();
  const pid_t server = ::fork();
  if (server == 0) {
    const std::string p = std::to_string(port);
    const std::string net = u.file("side.net.xml");
    const std::string routes = u.file("types.add.xml") + "," + u.file("cars.rou.xml");
    ::execlp("sumo", "sumo", "-n", net.c_str(), "-r", routes.c_str(), "--remote-port", p.c_str(),
             "--num-clients", "1", "--step-length", "0.1", "--no-step-log", "true", "--no-warnings",
             "true", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const CliResult r = runStandoff(std::string(kQuick) + "--net " + u.file("side.net.xml") +
                                  " --traci 127.0.0.1:" + std::to_string(port) + " " + args);
  int status = 0;
  ::kill(server, SIGTERM);
  ::waitpid(server, &status, 0);
  return r;
}

TEST(SumoInputs, FlowTargetOnATraciServerFollowsItsFirstVehicleAndSaysSo) {
  const UserScenario u = userScenario("traci_flow");
  const CliResult r = runAgainstServer(u, "--target F --out " + u.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readJson(u.file("out/summary.json"))["target"]["id"], "F.0");
  EXPECT_NE(r.err.find("--target F is a flow; following its first vehicle, F.0"), std::string::npos)
      << r.err;
}

TEST(SumoInputs, UnknownTargetOnATraciServerIsRefusedWithinTheRunsDuration) {
  // The server's flow runs all day: only the bound on the wait ends this.
  const UserScenario u = userScenario("traci_nobody");
  const CliResult r = runAgainstServer(u, "--target nobody --out " + u.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--target nobody: the vehicle had not departed by 20 s"), std::string::npos)
      << r.err;
}

TEST(SumoInputs, TargetThatNeverDepartsIsRefusedWithinTheRunsDuration) {
  // "ghost" has a broken route: SUMO drops it, while the all-day flow keeps traffic expected.
  const UserScenario u = userScenario("ghost");
  writeFile(u.file("user.sumocfg"),
            "<configuration><net-file value=\"side.net.xml\"/>"
            "<additional-files value=\"types.add.xml\"/><route-files value=\"cars.rou.xml\"/>"
            "</configuration>\n");
  const CliResult r = runStandoff(std::string(kQuick) + "--sumocfg " + u.file("user.sumocfg") +
                                  " --target ghost --out " + u.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--target ghost"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("had not departed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(u.file("out/summary.json")));
}

TEST(SumoInputs, UndeclaredTargetIsRefusedByCheckAndRun) {
  const UserScenario u = userScenario("nobody");
  writeFile(u.file("user.sumocfg"),
            "<configuration><net-file value=\"side.net.xml\"/>"
            "<additional-files value=\"types.add.xml\"/><route-files value=\"cars.rou.xml\"/>"
            "</configuration>\n");
  for (const char* check : {"--check ", ""}) {
    const CliResult r =
        runStandoff(std::string(kQuick) + check + "--sumocfg " + u.file("user.sumocfg") +
                    " --target nobody --out " + u.file("out"));
    EXPECT_EQ(r.exit_code, 2) << check << r.err;
    EXPECT_NE(r.err.find("--target nobody: no <vehicle>, <trip> or <flow>"), std::string::npos)
        << r.err;
  }
}

TEST(SumoInputs, MissingFileNamedByTheConfigIsBadInputForCheckAndRun) {
  const UserScenario u = userScenario("missing");
  writeFile(u.file("routes.sumocfg"),
            "<configuration><input><net-file value=\"side.net.xml\"/>"
            "<route-files value=\"cars.rou.xml, gone.rou.xml\"/></input></configuration>\n");
  writeFile(u.file("adds.sumocfg"),
            "<configuration><input><net-file value=\"side.net.xml\"/>"
            "<additional-files value=\"gone.add.xml\"/></input></configuration>\n");
  for (const std::string cfg : {"routes.sumocfg", "adds.sumocfg"})
    for (const char* check : {"--check ", ""}) {
      const CliResult r = runStandoff(std::string(kQuick) + check + "--sumocfg " + u.file(cfg) +
                                      " --target car --out " + u.file("out"));
      EXPECT_EQ(r.exit_code, 2) << cfg << check << r.err;
      EXPECT_NE(r.err.find(cfg.substr(0, 4) == "rout" ? "gone.rou.xml: no such file"
                                                      : "gone.add.xml: no such file"),
                std::string::npos)
          << r.err;
      EXPECT_FALSE(fs::exists(u.file("out/summary.json")));
    }
}

TEST(SumoInputs, ConfigStepLengthIsHonouredOrRefusedNamingBoth) {
  const UserScenario u = userScenario("step");
  const auto config = [&](const std::string& name, const std::string& step) {
    writeFile(u.file(name),
              "<configuration><input><net-file value=\"side.net.xml\"/>"
              "<additional-files value=\"types.add.xml\"/><route-files value=\"cars.rou.xml\"/>"
              "</input><time><begin value=\"1\"/><step-length value=\"" +
                  step + "\"/></time></configuration>\n");
    return u.file(name);
  };
  // control.Ts is 0.5 s: 0.25 s divides it, 0.2 s does not.
  const CliResult ok =
      runStandoff(std::string(kQuick) + "--sumocfg " + config("ok.sumocfg", "0.25") +
                  " --target car --out " + u.file("ok"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string replay = readFile(u.file("ok/sumo/run.sumocfg"));
  EXPECT_NE(replay.find("<step-length value=\"0.25\"/>"), std::string::npos) << replay;
  EXPECT_NE(replay.find("<begin value=\"1\"/>"), std::string::npos) << replay;
  for (const char* check : {"--check ", ""}) {
    const CliResult bad =
        runStandoff(std::string(kQuick) + check + "--sumocfg " + config("bad.sumocfg", "0.2") +
                    " --target car --out " + u.file("bad"));
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("step-length 0.2 s does not divide control.Ts 0.5 s"), std::string::npos)
        << bad.err;
  }
}

TEST(SumoInputs, ConfigEndBeforeTheRunsEndIsRefusedByCheckAndRun) {
  const UserScenario u = userScenario("end");
  writeFile(u.file("user.sumocfg"),
            "<configuration><input><net-file value=\"side.net.xml\"/>"
            "<route-files value=\"cars.rou.xml\"/><additional-files value=\"types.add.xml\"/>"
            "</input><time><begin value=\"5\"/><end value=\"15\"/></time></configuration>\n");
  for (const char* check : {"--check ", ""}) {
    const CliResult r =
        runStandoff(std::string(kQuick) + check + "--sumocfg " + u.file("user.sumocfg") +
                    " --target car --out " + u.file("out"));
    EXPECT_EQ(r.exit_code, 2) << check << r.err;
    EXPECT_NE(r.err.find("its end 15 s comes before the run's end 25 s"), std::string::npos)
        << r.err;
  }
}

TEST(SumoInputs, ConfigBeginIsWhereTheTrafficStarts) {
  const UserScenario u = userScenario("begin");
  writeFile(u.file("user.sumocfg"),
            "<configuration><input><net-file value=\"side.net.xml\"/></input>"
            "<time><begin value=\"500\"/></time></configuration>\n");
  const CliResult r = runStandoff(
      std::string(kQuick) + "--sumocfg " + u.file("user.sumocfg") +
      " --set traffic.warmup_s=10 --set traffic.target_min_route_m=300 --out " + u.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The random target departs after the warm-up counted from <begin>, not from 0.
  const std::string route = readFile(u.file("out/sumo/target.rou.xml"));
  const size_t at = route.find("depart=\"");
  ASSERT_NE(at, std::string::npos) << route;
  EXPECT_NEAR(std::stod(route.substr(at + 8)), 510, 1) << route;
}

}  // namespace
}  // namespace standoff::test
