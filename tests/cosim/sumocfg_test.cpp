// A user's .sumocfg read as SUMO reads it (cosim/sumocfg), and the declarations --target looks
// up in its route files (cosim/route_vehicles).
#include "cosim/sumocfg.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cosim/route_vehicles.h"

namespace standoff::cosim {
namespace {
namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

class SumoConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("sumocfg_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "nets");
    for (const char* f : {"nets/a.net.xml", "r1.rou.xml", "r2.rou.xml", "v.add.xml"})
      write(f, "<x/>");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string error(const std::string& cfg) {
    try {
      readSumoConfig(file(cfg));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(SumoConfigTest, ReadsGroupedOptionsAndResolvesPathsAgainstTheFilesFolder) {
  write("c.sumocfg",
        "<configuration><input><net-file value=\"nets/a.net.xml\"/>"
        "<route-files value=\"r1.rou.xml,r2.rou.xml\"/><additional-files value=\"v.add.xml\"/>"
        "</input></configuration>");
  const SumoConfigFiles f = readSumoConfig(file("c.sumocfg"));
  EXPECT_EQ(f.net, file("nets/a.net.xml"));
  EXPECT_THAT(f.routes, ElementsAre(file("r1.rou.xml"), file("r2.rou.xml")));
  EXPECT_THAT(f.additionals, ElementsAre(file("v.add.xml")));
  EXPECT_FALSE(f.step_length_s);
  EXPECT_FALSE(f.begin_s);
}

TEST_F(SumoConfigTest, AcceptsAnyRootUngroupedOptionsSynonymsAndSpaceSeparatedLists) {
  // As some of SUMO's own scenarios are written; SUMO itself loads this file.
  write("c.sumocfg",
        "<sumoConfiguration><net value=\"nets/a.net.xml\"/><r value=\"r1.rou.xml r2.rou.xml\"/>"
        "<additional value=\"v.add.xml\"/><b value=\"100\"/><e value=\"900\"/>"
        "<step-length value=\"0.25\"/></sumoConfiguration>");
  const SumoConfigFiles f = readSumoConfig(file("c.sumocfg"));
  EXPECT_EQ(f.net, file("nets/a.net.xml"));
  EXPECT_THAT(f.routes, ElementsAre(file("r1.rou.xml"), file("r2.rou.xml")));
  EXPECT_THAT(f.additionals, ElementsAre(file("v.add.xml")));
  EXPECT_EQ(f.begin_s, 100);
  EXPECT_EQ(f.end_s, 900);
  EXPECT_EQ(f.step_length_s, 0.25);
}

TEST_F(SumoConfigTest, EndMinusOneMeansNoEnd) {
  write("c.sumocfg", "<c><net-file value=\"nets/a.net.xml\"/><end value=\"-1\"/></c>");
  EXPECT_FALSE(readSumoConfig(file("c.sumocfg")).end_s);
}

TEST_F(SumoConfigTest, EveryNamedFileMustExist) {
  write("net.sumocfg", "<configuration><net-file value=\"nets/gone.net.xml\"/></configuration>");
  write("rou.sumocfg",
        "<configuration><net-file value=\"nets/a.net.xml\"/>"
        "<route-files value=\"r1.rou.xml,gone.rou.xml\"/></configuration>");
  write("add.sumocfg",
        "<configuration><net-file value=\"nets/a.net.xml\"/>"
        "<additional-files value=\"gone.add.xml\"/></configuration>");
  EXPECT_THAT(error("net.sumocfg"), HasSubstr("net-file " + file("nets/gone.net.xml")));
  EXPECT_THAT(error("rou.sumocfg"), HasSubstr("route-files " + file("gone.rou.xml")));
  EXPECT_THAT(error("add.sumocfg"), HasSubstr("additional-files " + file("gone.add.xml")));
  EXPECT_THAT(error("add.sumocfg"), HasSubstr("no such file"));
}

TEST_F(SumoConfigTest, RefusesWhatSumoRefuses) {
  write("twice.sumocfg",
        "<configuration><net-file value=\"nets/a.net.xml\"/><n value=\"nets/a.net.xml\"/>"
        "</configuration>");
  write("nonet.sumocfg", "<configuration><route-files value=\"r1.rou.xml\"/></configuration>");
  write("time.sumocfg",
        "<configuration><net-file value=\"nets/a.net.xml\"/><begin value=\"soon\"/>"
        "</configuration>");
  write("notxml.sumocfg", "net-file=a.net.xml");
  EXPECT_THAT(error("twice.sumocfg"), HasSubstr("'net-file' is set twice"));
  EXPECT_THAT(error("nonet.sumocfg"), HasSubstr("names no <net-file>"));
  EXPECT_THAT(error("time.sumocfg"), HasSubstr("<begin value=\"soon\"> is not a time"));
  EXPECT_THAT(error("notxml.sumocfg"), HasSubstr("not a readable XML file"));
  EXPECT_THAT(error("missing.sumocfg"), HasSubstr("no such SUMO configuration file"));
}

TEST_F(SumoConfigTest, FindsVehiclesTripsAndFlowsInRouteAndAdditionalFiles) {
  write("r1.rou.xml",
        "<routes><vehicle id=\"car\" depart=\"12.5\"><route edges=\"a b\"/></vehicle>"
        "<trip id=\"t\" depart=\"now\" from=\"a\" to=\"b\"/></routes>");
  write("v.add.xml",
        "<additional><routes><flow id=\"F\" begin=\"30\" period=\"5\"/></routes>"
        "</additional>");
  const std::vector<std::string> files{file("r1.rou.xml"), file("v.add.xml")};
  const auto car = findDeclaredVehicle(files, "car");
  ASSERT_TRUE(car);
  EXPECT_EQ(car->kind, DeclaredVehicle::Kind::Vehicle);
  EXPECT_EQ(car->depart_s, 12.5);
  const auto trip = findDeclaredVehicle(files, "t");
  ASSERT_TRUE(trip);
  EXPECT_EQ(trip->kind, DeclaredVehicle::Kind::Trip);
  EXPECT_FALSE(trip->depart_s);
  const auto flow = findDeclaredVehicle(files, "F");
  ASSERT_TRUE(flow);
  EXPECT_EQ(flow->kind, DeclaredVehicle::Kind::Flow);
  EXPECT_EQ(flow->file, file("v.add.xml"));
  EXPECT_EQ(flow->depart_s, 30);
  EXPECT_FALSE(findDeclaredVehicle(files, "nobody"));
  EXPECT_EQ(firstFlowVehicle("F"), "F.0");
}

}  // namespace
}  // namespace standoff::cosim
