// Whether a TraCI server fits the run: its step must divide control.Ts and its network must be
// the one we read.
#include "cosim/traci_server_check.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

ServerFacts server(double step_s) {
  ServerFacts f;
  f.address = "--traci 127.0.0.1:9";
  f.step_s = step_s;
  return f;
}

TEST(ServerStepsPerControlStep, WholeMultiplesAreStepCounts) {
  EXPECT_EQ(serverStepsPerControlStep(server(0.1), 0.5), 5);
  EXPECT_EQ(serverStepsPerControlStep(server(0.25), 0.5), 2);
  EXPECT_EQ(serverStepsPerControlStep(server(1), 1), 1);
  EXPECT_EQ(serverStepsPerControlStep(server(0.05), 0.5), 10);
}

TEST(ServerStepsPerControlStep, AStepThatDoesNotDivideTsNamesBoth) {
  try {
    serverStepsPerControlStep(server(0.2), 0.5);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--traci 127.0.0.1:9"), std::string::npos) << m;
    EXPECT_NE(m.find("step length 0.2 s"), std::string::npos) << m;
    EXPECT_NE(m.find("control.Ts = 0.5 s"), std::string::npos) << m;
    EXPECT_NE(m.find("control.Ts=0.6"), std::string::npos) << m;
  }
  EXPECT_THROW(serverStepsPerControlStep(server(1), 0.5), InputError);
  EXPECT_THROW(serverStepsPerControlStep(server(0), 0.5), InputError);
  EXPECT_THROW(serverStepsPerControlStep(server(0.5 + 1e-6), 0.5), InputError);
}

class AcceptTraciServer : public testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs this suite's tests in parallel processes.
    dir_ = testing::TempDir() + "traci_server_check_" +
           testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::create_directories(dir_);
    net_ = dir_ + "/line.net.xml";
    std::ofstream(net_) << "<net><location convBoundary=\"0,0,100,10\"/>"
                           "<edge id=\"e\" from=\"a\" to=\"b\"><lane id=\"e_0\" index=\"0\" "
                           "speed=\"10\" length=\"100\" shape=\"0,0 100,0\"/></edge>"
                           "<edge id=\":j_0\" function=\"internal\"><lane id=\":j_0_0\" "
                           "index=\"0\" speed=\"10\" length=\"1\" shape=\"0,0 1,0\"/></edge></net>";
    facts_ = server(0.1);
    facts_.net_file = net_;
    facts_.boundary_m = {0, 0, 100, 10};
    facts_.non_internal_edges = 1;
  }
  std::string dir_, net_;
  ServerFacts facts_;
  ChaseRequest request_;
};

TEST_F(AcceptTraciServer, TakesTheServersNetworkWhenNoneIsGiven) {
  ResolvedInputs in;
  acceptTraciServer(request_, facts_, in);
  EXPECT_EQ(in.net_path, std::filesystem::absolute(net_).lexically_normal().string());
  ASSERT_TRUE(in.network);
  EXPECT_EQ(in.server_step_s, 0.1);
}

TEST_F(AcceptTraciServer, RefusesAServerNetworkItCannotRead) {
  facts_.net_file = dir_ + "/elsewhere.net.xml";
  ResolvedInputs in;
  try {
    acceptTraciServer(request_, facts_, in);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("give --net"), std::string::npos) << e.what();
  }
}

TEST_F(AcceptTraciServer, RefusesAGivenNetworkThatIsNotTheServers) {
  ResolvedInputs in;
  in.net_path = net_;
  in.network = sumo_net::loadRoadNetwork(net_);
  facts_.non_internal_edges = 2;
  EXPECT_THROW(acceptTraciServer(request_, facts_, in), InputError);
  facts_.non_internal_edges = 1;
  facts_.boundary_m = {0, 0, 200, 10};
  EXPECT_THROW(acceptTraciServer(request_, facts_, in), InputError);
  facts_.boundary_m = {0, 0, 100.001, 10};  // the same file, printed with other rounding
  EXPECT_NO_THROW(acceptTraciServer(request_, facts_, in));
}

TEST_F(AcceptTraciServer, RefusesAStepThatDoesNotDivideTs) {
  facts_.step_s = 0.2;
  ResolvedInputs in;
  EXPECT_THROW(acceptTraciServer(request_, facts_, in), InputError);
  EXPECT_FALSE(in.network);  // refused before anything was read
}

}  // namespace
}  // namespace standoff::cosim
