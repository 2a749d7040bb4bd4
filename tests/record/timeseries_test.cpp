#include "record/timeseries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace standoff::record {
namespace {

TimeseriesRow awkwardRow() {
  TimeseriesRow row;
  row.guidance = "nmpc";
  row.t = 0.1 + 0.2;  // not exactly 0.3: a round trip must keep every bit
  row.uav = 1;
  row.x = -1234.5678901234567;
  row.y = 1e-300;
  row.psi = M_PI;
  row.v = 30.000000000000004;
  row.omega = -0.0;
  row.u_v = 25;
  row.u_omega = 1.0 / 3.0;
  row.target_x = 5e15 + 1;
  row.target_y = 2.5;
  row.target_vx = -7.25;
  row.target_vy = 1e22;
  row.est_x = std::nextafter(1.0, 2.0);
  row.est_y = 4.9e-324;  // smallest denormal
  row.est_vx = 0.1;
  row.est_vy = -0.7;
  row.range_m = std::numeric_limits<double>::quiet_NaN();
  row.standoff_error_m = 12.125;
  row.phase_deg = 179.99999999999997;
  row.solve_us = 1234.5;
  row.iterations = 17;
  row.est_pxx = 100.5;
  row.est_pxy = -3.25;
  row.est_pyy = 99.75;
  row.target_heading = -M_PI / 2;
  row.measured = false;
  row.lost = true;
  row.team_n = 3;
  row.partner_age_steps = "-;1;9";
  row.solve_status = "max_iterations";
  row.ground_speed = 47.125;
  row.wind_x = -6.5;
  row.wind_y = 1.0 / 3.0;
  row.blocked = true;
  return row;
}

bool sameBits(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expectIdentical(const TimeseriesRow& a, const TimeseriesRow& b) {
  EXPECT_EQ(a.guidance, b.guidance);
  EXPECT_EQ(a.uav, b.uav);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.measured, b.measured);
  EXPECT_EQ(a.lost, b.lost);
  EXPECT_EQ(a.team_n, b.team_n);
  EXPECT_EQ(a.partner_age_steps, b.partner_age_steps);
  EXPECT_EQ(a.solve_status, b.solve_status);
  EXPECT_EQ(a.blocked, b.blocked);
  const double TimeseriesRow::*reals[] = {&TimeseriesRow::t,
                                          &TimeseriesRow::x,
                                          &TimeseriesRow::y,
                                          &TimeseriesRow::psi,
                                          &TimeseriesRow::v,
                                          &TimeseriesRow::omega,
                                          &TimeseriesRow::u_v,
                                          &TimeseriesRow::u_omega,
                                          &TimeseriesRow::target_x,
                                          &TimeseriesRow::target_y,
                                          &TimeseriesRow::target_vx,
                                          &TimeseriesRow::target_vy,
                                          &TimeseriesRow::est_x,
                                          &TimeseriesRow::est_y,
                                          &TimeseriesRow::est_vx,
                                          &TimeseriesRow::est_vy,
                                          &TimeseriesRow::range_m,
                                          &TimeseriesRow::standoff_error_m,
                                          &TimeseriesRow::phase_deg,
                                          &TimeseriesRow::solve_us,
                                          &TimeseriesRow::est_pxx,
                                          &TimeseriesRow::est_pxy,
                                          &TimeseriesRow::est_pyy,
                                          &TimeseriesRow::target_heading,
                                          &TimeseriesRow::ground_speed,
                                          &TimeseriesRow::wind_x,
                                          &TimeseriesRow::wind_y};
  for (auto member : reals) {
    EXPECT_TRUE(sameBits(a.*member, b.*member)) << a.*member << " vs " << b.*member;
  }
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "/render_timeseries_" + name;
}

TEST(Timeseries, HeaderStartsWithTheContractColumnsInOrder) {
  const std::string contract =
      "guidance,t,uav,x,y,psi,v,omega,u_v,u_omega,target_x,target_y,target_vx,target_vy,est_x,"
      "est_y,est_vx,est_vy,range_m,standoff_error_m,phase_deg,solve_us,iterations";
  EXPECT_EQ(timeseriesHeader().substr(0, contract.size()), contract);
  EXPECT_EQ(timeseriesHeader().substr(contract.size()),
            ",est_pxx,est_pxy,est_pyy,target_heading,measured,lost,team_n,partner_age_steps,solve_"
            "status,ground_speed,wind_x,wind_y,blocked");
}

TEST(Timeseries, WriteThenReadGivesIdenticalBits) {
  const std::string path = tempPath("roundtrip.csv");
  TimeseriesRow second = awkwardRow();
  second.guidance = "lvfg";
  second.range_m = 501.25;
  second.measured = true;
  second.lost = false;
  {
    std::ofstream out(path);
    writeTimeseriesHeader(out);
    writeTimeseriesRow(out, awkwardRow());
    writeTimeseriesRow(out, second);
  }
  const auto rows = readTimeseries(path);
  ASSERT_EQ(rows.size(), 2u);
  expectIdentical(rows[0], awkwardRow());
  expectIdentical(rows[1], second);
  std::remove(path.c_str());
}

TEST(Timeseries, TheGeoLayoutAppendsLonLatColumnsThatReadBackExactly) {
  EXPECT_EQ(timeseriesHeader(TimeseriesLayout{true}),
            timeseriesHeader() + ",lon,lat,target_lon,target_lat,est_lon,est_lat");
  TimeseriesRow row = awkwardRow();
  row.lon = 13.401409499020115, row.lat = 52.52177404452236;
  row.target_lon = -0.1, row.target_lat = 1e-300;
  row.est_lon = 179.99999999999997, row.est_lat = -89.5;
  std::istringstream in(timeseriesHeader(TimeseriesLayout{true}) + "\n" +
                        formatTimeseriesRow(row, TimeseriesLayout{true}) + "\n");
  const auto back = readTimeseries(in, "geo");
  ASSERT_EQ(back.size(), 1u);
  for (auto member : {&TimeseriesRow::lon, &TimeseriesRow::lat, &TimeseriesRow::target_lon,
                      &TimeseriesRow::target_lat, &TimeseriesRow::est_lon, &TimeseriesRow::est_lat})
    EXPECT_EQ(back[0].*member, row.*member);
  // Without the geo layout the columns are not written, and read back as NaN.
  EXPECT_EQ(formatTimeseriesRow(row).find("13.4014"), std::string::npos);
  EXPECT_TRUE(std::isnan(roundTripThroughText(row).lon));
}

TEST(Timeseries, MissingRangeIsWrittenAsNan) {
  TimeseriesRow row = awkwardRow();
  const std::string line = formatTimeseriesRow(row);
  EXPECT_NE(line.find(",nan,"), std::string::npos) << line;
}

TEST(Timeseries, EmptyRangeReadsAsNan) {
  std::string line = formatTimeseriesRow(awkwardRow());
  const auto pos = line.find(",nan,");
  line.replace(pos, 5, ",,");
  std::istringstream in(timeseriesHeader() + "\n" + line + "\n");
  const auto rows = readTimeseries(in, "mem");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(std::isnan(rows[0].range_m));
}

TEST(Timeseries, ShortestFormIsShort) {
  EXPECT_EQ(formatShortest(0.5), "0.5");
  EXPECT_EQ(formatShortest(600), "600");
  EXPECT_EQ(formatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(Timeseries, ContractOnlyFileReadsWithDefaultExtras) {
  std::istringstream in(
      "guidance,t,uav,x,y,psi,v,omega,u_v,u_omega,target_x,target_y,target_vx,target_vy,est_x,"
      "est_y,est_vx,est_vy,range_m,standoff_error_m,phase_deg,solve_us,iterations\n"
      "lvfg,0.5,0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,500,1,180,20,0\n");
  const auto rows = readTimeseries(in, "mem");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].guidance, "lvfg");
  EXPECT_EQ(rows[0].range_m, 500);
  EXPECT_FALSE(rows[0].lost);
  EXPECT_EQ(rows[0].team_n, 0);
  EXPECT_EQ(rows[0].partner_age_steps, "");
}

TEST(Timeseries, RoundTripHelperMatchesFileRoundTrip) {
  expectIdentical(roundTripThroughText(awkwardRow()), awkwardRow());
}

void expectErrorMentions(const std::string& text, const std::string& fragment) {
  std::istringstream in(text);
  try {
    readTimeseries(in, "run/timeseries.csv");
    FAIL() << "no error for: " << text;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Timeseries, MalformedNumberNamesFileLineAndColumn) {
  std::string line = formatTimeseriesRow(awkwardRow());
  line.replace(line.find(",1,"), 3, ",one,");  // the uav column
  expectErrorMentions(timeseriesHeader() + "\n" + formatTimeseriesRow(awkwardRow()) + "\n" + line,
                      "run/timeseries.csv:3: column 'uav'");
}

TEST(Timeseries, WrongFieldCountIsAnError) {
  expectErrorMentions(timeseriesHeader() + "\nnmpc,0.5,0\n", "run/timeseries.csv:2: expected");
}

TEST(Timeseries, MissingContractColumnIsAnError) {
  expectErrorMentions("guidance,t,uav\nnmpc,0,0\n",
                      "run/timeseries.csv:1: header lacks column 'x'");
}

TEST(Timeseries, EmptyFileIsAnError) { expectErrorMentions("", "run/timeseries.csv:1: empty"); }

TEST(Timeseries, MissingFileNamesThePath) {
  try {
    readTimeseries("/nonexistent/dir/timeseries.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/timeseries.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace standoff::record
