#include "record/traffic.h"

#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "record/csv_fields.h"
#include "record/timeseries.h"

namespace standoff::record {
namespace {

// A SUMO id holds no comma or newline in practice; one that did would break the columns, so it
// is written with those replaced.
std::string oneField(const std::string& text) {
  std::string field = text;
  for (char& c : field)
    if (c == ',' || c == '\n' || c == '\r') c = '_';
  return field;
}

double realField(std::string_view text, const std::string& source, std::size_t line) {
  double value = 0;
  if (!csv::parseNumber(text, value))
    csv::fail(source, line, "not a number '" + std::string(text) + "'");
  return value;
}

}  // namespace

const std::string& trafficHeader() {
  static const std::string header = "t,id,x,y,heading,length_m";
  return header;
}

void writeTrafficHeader(std::ostream& out) { out << trafficHeader() << '\n'; }

void writeTrafficRow(std::ostream& out, const TrafficRow& row) {
  out << formatShortest(row.t) << ',' << oneField(row.id) << ',' << formatShortest(row.x) << ','
      << formatShortest(row.y) << ',' << formatShortest(row.heading) << ','
      << formatShortest(row.length_m) << '\n';
}

std::vector<TrafficRow> readTraffic(std::istream& in, const std::string& source_name) {
  std::vector<TrafficRow> rows;
  csv::readRows<6>(in, source_name, trafficHeader(),
                   [&](const std::string_view* f, std::size_t line) {
                     TrafficRow row;
                     row.t = realField(f[0], source_name, line);
                     row.id = std::string(f[1]);
                     row.x = realField(f[2], source_name, line);
                     row.y = realField(f[3], source_name, line);
                     row.heading = realField(f[4], source_name, line);
                     row.length_m = realField(f[5], source_name, line);
                     rows.push_back(std::move(row));
                   });
  return rows;
}

std::vector<TrafficRow> readTraffic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return readTraffic(in, path);
}

const std::string& signalsHeader() {
  static const std::string header = "t,tls,state";
  return header;
}

void writeSignalsHeader(std::ostream& out) { out << signalsHeader() << '\n'; }

void writeSignalRow(std::ostream& out, const SignalRow& row) {
  out << formatShortest(row.t) << ',' << oneField(row.tls) << ',' << oneField(row.state) << '\n';
}

std::vector<SignalRow> readSignals(std::istream& in, const std::string& source_name) {
  std::vector<SignalRow> rows;
  csv::readRows<3>(
      in, source_name, signalsHeader(), [&](const std::string_view* f, std::size_t line) {
        rows.push_back({realField(f[0], source_name, line), std::string(f[1]), std::string(f[2])});
      });
  return rows;
}

std::vector<SignalRow> readSignals(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return readSignals(in, path);
}

}  // namespace standoff::record
