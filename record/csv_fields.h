#pragma once
// The pieces every reader of a run's CSV files shares (timeseries.csv, traffic.csv,
// signals.csv): the "file:line: what" error, splitting a line into its fields, Windows line
// ends, and a number that must be the whole field. Internal to record/.
#include <cstddef>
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

}  // namespace standoff::record::csv
