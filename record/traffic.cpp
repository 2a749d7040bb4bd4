#include "record/traffic.h"

#include <charconv>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "record/timeseries.h"

namespace standoff::record {
namespace {

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

bool parseReal(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

}  // namespace

const std::string& trafficHeader() {
  static const std::string header = "t,id,x,y,heading,length_m";
  return header;
}

void writeTrafficHeader(std::ostream& out) { out << trafficHeader() << '\n'; }

void writeTrafficRow(std::ostream& out, const TrafficRow& row) {
  // A SUMO id holds no comma or newline in practice; one that did would break the columns, so
  // it is written with those replaced.
  std::string id = row.id;
  for (char& c : id)
    if (c == ',' || c == '\n' || c == '\r') c = '_';
  out << formatShortest(row.t) << ',' << id << ',' << formatShortest(row.x) << ','
      << formatShortest(row.y) << ',' << formatShortest(row.heading) << ','
      << formatShortest(row.length_m) << '\n';
}

std::vector<TrafficRow> readTraffic(std::istream& in, const std::string& source_name) {
  std::string line;
  std::size_t number = 1;
  if (!std::getline(in, line)) fail(source_name, 1, "empty file (no header line)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != trafficHeader()) fail(source_name, 1, "header is not '" + trafficHeader() + "'");
  std::vector<TrafficRow> rows;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::string_view fields[6];
    std::size_t start = 0;
    int n = 0;
    for (; n < 6; ++n) {
      const std::size_t comma = line.find(',', start);
      fields[n] =
          std::string_view(line).substr(start, comma == std::string::npos ? comma : comma - start);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (n != 5) fail(source_name, number, "expected 6 fields");
    TrafficRow row;
    row.id = std::string(fields[1]);
    double* reals[] = {&row.t, &row.x, &row.y, &row.heading, &row.length_m};
    const int columns[] = {0, 2, 3, 4, 5};
    for (int i = 0; i < 5; ++i)
      if (!parseReal(fields[columns[i]], *reals[i]))
        fail(source_name, number, "not a number '" + std::string(fields[columns[i]]) + "'");
    rows.push_back(std::move(row));
  }
  if (in.bad()) fail(source_name, number, "read error");
  return rows;
}

std::vector<TrafficRow> readTraffic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return readTraffic(in, path);
}

}  // namespace standoff::record
