#pragma once
// The pieces every reader of a run's CSV files shares (timeseries.csv, traffic.csv,
// signals.csv, buildings.csv): the "file:line: what" error, splitting a line into its fields,
// Windows line ends, and a number that must be the whole field. Internal to record/.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace standoff::record::csv {

// Throws std::runtime_error("source:line: what").
[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& what);

std::vector<std::string_view> splitFields(std::string_view line);

void stripCarriageReturn(std::string& line);

// The whole of `text` as a decimal number; false on junk or an empty field.
bool parseNumber(std::string_view text, double& value);

// Reads a file of `header` and rows of exactly n comma-separated fields, calling row(fields,
// line) for each; throws "source:line: what" on a wrong header or field count. Returns the
// number of the last line read.
template <int n, class Row>
std::size_t readRows(std::istream& in, const std::string& source, const std::string& header,
                     Row row) {
  std::string line;
  std::size_t number = 1;
  if (!std::getline(in, line)) fail(source, 1, "empty file (no header line)");
  stripCarriageReturn(line);
  if (line != header) fail(source, 1, "header is not '" + header + "'");
  while (std::getline(in, line)) {
    ++number;
    stripCarriageReturn(line);
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = splitFields(line);
    if (fields.size() != static_cast<std::size_t>(n))
      fail(source, number, "expected " + std::to_string(n) + " fields");
    row(fields.data(), number);
  }
  if (in.bad()) fail(source, number, "read error");
  return number;
}

}  // namespace standoff::record::csv
