// buildings.csv: written and read back exactly; malformed files refused with file:line.
#include "record/buildings.h"

#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace standoff::record {
namespace {

using ::testing::HasSubstr;

TEST(BuildingsCsv, WriteThenReadGivesTheSameBuildings) {
  const std::vector<BuildingRecord> written = {
      {25.5, {{0, 0}, {10, 0}, {10, 1.0 / 3.0}}},
      {3e1, {{-5.25, 7}, {-4, 7}, {-4, 9}, {-5.25, 9}}},
  };
  std::stringstream text;
  writeBuildings(text, written);
  const auto read = readBuildings(text, "buildings.csv");
  ASSERT_EQ(read.size(), written.size());
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].height_m, written[i].height_m);
    EXPECT_EQ(read[i].footprint, written[i].footprint);  // shortest round-trip: exact
  }
  std::stringstream empty;
  writeBuildings(empty, {});
  EXPECT_TRUE(readBuildings(empty, "none.csv").empty());
}

TEST(BuildingsCsv, MalformedFilesAreRefusedWithTheirLine) {
  const auto fails = [](const std::string& text) {
    std::stringstream in(text);
    try {
      readBuildings(in, "b.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(fails("t,x,y\n"), HasSubstr("b.csv:1"));
  EXPECT_THAT(fails("building,height_m,x,y\n0,5,0,0\n0,5,1,0\n1,5,0,0\n"),
              HasSubstr("fewer than 3"));
  EXPECT_THAT(fails("building,height_m,x,y\n1,5,0,0\n"), HasSubstr("b.csv:2"));
  EXPECT_THAT(fails("building,height_m,x,y\n0,5,0,zz\n"), HasSubstr("not a finite number"));
}

}  // namespace
}  // namespace standoff::record
