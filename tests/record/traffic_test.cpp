#include "record/traffic.h"

#include <sstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace standoff::record {
namespace {

TEST(Traffic, WriteThenReadGivesIdenticalBits) {
  const TrafficRow a{0.5, "bg15", 1225.6236799127958, 1748.0150694009901, -0.1384099036060971, 5};
  const TrafficRow b{1.0, "flow.3", -1e-300, 3.0e7, 3.141592653589793, 12.5};
  std::stringstream text;
  writeTrafficHeader(text);
  writeTrafficRow(text, a);
  writeTrafficRow(text, b);
  const auto rows = readTraffic(text, "mem");
  ASSERT_EQ(rows.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const TrafficRow& want = i == 0 ? a : b;
    EXPECT_EQ(rows[i].t, want.t);
    EXPECT_EQ(rows[i].id, want.id);
    EXPECT_EQ(rows[i].x, want.x);
    EXPECT_EQ(rows[i].y, want.y);
    EXPECT_EQ(rows[i].heading, want.heading);
    EXPECT_EQ(rows[i].length_m, want.length_m);
  }
}

TEST(Traffic, AnIdWithACommaStaysOneColumn) {
  std::stringstream text;
  writeTrafficHeader(text);
  writeTrafficRow(text, {0, "odd,id", 1, 2, 3, 4});
  EXPECT_EQ(readTraffic(text, "mem").front().id, "odd_id");
}

TEST(Traffic, MalformedFilesAreRefusedWithTheirLine) {
  auto error = [](const std::string& content) {
    std::istringstream in(content);
    try {
      readTraffic(in, "run/traffic.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error(""), testing::HasSubstr("run/traffic.csv:1: empty"));
  EXPECT_THAT(error("t,x\n"), testing::HasSubstr("run/traffic.csv:1: header"));
  EXPECT_THAT(error(trafficHeader() + "\n0.5,a,1,2,3\n"),
              testing::HasSubstr("run/traffic.csv:2: expected 6 fields"));
  EXPECT_THAT(error(trafficHeader() + "\n0.5,a,1,2,3,4,5\n"),
              testing::HasSubstr("run/traffic.csv:2: expected 6 fields"));
  EXPECT_THAT(error(trafficHeader() + "\n0.5,a,1,x,3,4\n"),
              testing::HasSubstr("run/traffic.csv:2: not a number 'x'"));
}

TEST(Signals, WriteThenReadGivesTheRowsBack) {
  std::stringstream text;
  writeSignalsHeader(text);
  writeSignalRow(text, {0.5, "n4_5", "rrrrGGGggrrrrGGGgg"});
  writeSignalRow(text, {1.0, "joined,tls", "yyrr"});
  const auto rows = readSignals(text, "mem");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].t, 0.5);
  EXPECT_EQ(rows[0].tls, "n4_5");
  EXPECT_EQ(rows[0].state, "rrrrGGGggrrrrGGGgg");
  EXPECT_EQ(rows[1].tls, "joined_tls");
  std::istringstream bad(signalsHeader() + "\nx,a,rr\n");
  EXPECT_THROW(readSignals(bad, "mem"), std::runtime_error);
}

}  // namespace
}  // namespace standoff::record
