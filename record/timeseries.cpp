#include "record/timeseries.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "record/csv_fields.h"

namespace standoff::record {
namespace {

using csv::fail;
using csv::splitFields;
using csv::stripCarriageReturn;

enum class Kind { kText, kReal, kInteger, kFlag };

// One column of the file: its name and where it lives in TimeseriesRow. A table rather than
// hand-written code per column, so writer, reader and header can never disagree on the order.
struct Column {
  const char* name;
  Kind kind;
  double TimeseriesRow::*real = nullptr;
  int TimeseriesRow::*integer = nullptr;
  bool TimeseriesRow::*flag = nullptr;
  std::string TimeseriesRow::*text = nullptr;
  bool required = true;       // contract columns must be present; extras are optional
  bool empty_is_nan = false;  // range_m may be left empty when there was no measurement
  bool geo = false;           // written only with TimeseriesLayout::geo
};

bool written(const Column& c, TimeseriesLayout layout) { return !c.geo || layout.geo; }

Column real(const char* name, double TimeseriesRow::*member, bool required = true,
            bool empty_is_nan = false) {
  Column c{name, Kind::kReal};
  c.real = member;
  c.required = required;
  c.empty_is_nan = empty_is_nan;
  return c;
}
Column integer(const char* name, int TimeseriesRow::*member, bool required = true) {
  Column c{name, Kind::kInteger};
  c.integer = member;
  c.required = required;
  return c;
}
Column text(const char* name, std::string TimeseriesRow::*member, bool required = true) {
  Column c{name, Kind::kText};
  c.text = member;
  c.required = required;
  return c;
}
Column geo(const char* name, double TimeseriesRow::*member) {
  Column c = real(name, member, false);
  c.geo = true;
  return c;
}
Column flag(const char* name, bool TimeseriesRow::*member) {
  Column c{name, Kind::kFlag};
  c.flag = member;
  c.required = false;
  return c;
}

using R = TimeseriesRow;
const std::array<Column, 42>& columns() {
  static const std::array<Column, 42> table = {
      text("guidance", &R::guidance),
      real("t", &R::t),
      integer("uav", &R::uav),
      real("x", &R::x),
      real("y", &R::y),
      real("psi", &R::psi),
      real("v", &R::v),
      real("omega", &R::omega),
      real("u_v", &R::u_v),
      real("u_omega", &R::u_omega),
      real("target_x", &R::target_x),
      real("target_y", &R::target_y),
      real("target_vx", &R::target_vx),
      real("target_vy", &R::target_vy),
      real("est_x", &R::est_x),
      real("est_y", &R::est_y),
      real("est_vx", &R::est_vx),
      real("est_vy", &R::est_vy),
      real("range_m", &R::range_m, true, true),
      real("standoff_error_m", &R::standoff_error_m),
      real("phase_deg", &R::phase_deg),
      real("solve_us", &R::solve_us),
      integer("iterations", &R::iterations),
      real("est_pxx", &R::est_pxx, false),
      real("est_pxy", &R::est_pxy, false),
      real("est_pyy", &R::est_pyy, false),
      real("target_heading", &R::target_heading, false),
      flag("measured", &R::measured),
      flag("lost", &R::lost),
      integer("team_n", &R::team_n, false),
      text("partner_age_steps", &R::partner_age_steps, false),
      text("solve_status", &R::solve_status, false),
      real("ground_speed", &R::ground_speed, false, true),
      real("wind_x", &R::wind_x, false),
      real("wind_y", &R::wind_y, false),
      flag("blocked", &R::blocked),
      geo("lon", &R::lon),
      geo("lat", &R::lat),
      geo("target_lon", &R::target_lon),
      geo("target_lat", &R::target_lat),
      geo("est_lon", &R::est_lon),
      geo("est_lat", &R::est_lat),
  };
  return table;
}

void appendShortest(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";  // one spelling for every NaN payload/sign
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void appendInteger(std::string& out, long long value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

// A number, or NaN as the writer spells it (and as other tools do).
bool parseReal(std::string_view text, double& value) {
  if (text == "nan" || text == "NaN" || text == "-nan") {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  return csv::parseNumber(text, value);
}

bool parseInteger(std::string_view text, int& value) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && !text.empty();
}

// Position of each known column in the file's header (-1 = absent).
std::vector<int> mapHeader(std::string_view header, const std::string& source) {
  const auto names = splitFields(header);
  std::vector<int> position(columns().size(), -1);
  for (std::size_t i = 0; i < columns().size(); ++i) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (names[j] == columns()[i].name) {
        if (position[i] >= 0)
          fail(source, 1, std::string("duplicate column '") + columns()[i].name + "'");
        position[i] = static_cast<int>(j);
      }
    }
    if (position[i] < 0 && columns()[i].required) {
      fail(source, 1, std::string("header lacks column '") + columns()[i].name + "'");
    }
  }
  return position;
}

}  // namespace

const std::string& timeseriesHeader(TimeseriesLayout layout) {
  static const auto header = [](TimeseriesLayout l) {
    std::string h;
    for (const Column& c : columns()) {
      if (!written(c, l)) continue;
      if (!h.empty()) h += ',';
      h += c.name;
    }
    return h;
  };
  static const std::string plain = header(TimeseriesLayout{false});
  static const std::string with_geo = header(TimeseriesLayout{true});
  return layout.geo ? with_geo : plain;
}

void writeTimeseriesHeader(std::ostream& out, TimeseriesLayout layout) {
  out << timeseriesHeader(layout) << '\n';
}

std::string formatShortest(double value) {
  std::string text;
  appendShortest(text, value);
  return text;
}

std::string formatTimeseriesRow(const TimeseriesRow& row, TimeseriesLayout layout) {
  std::string line;
  line.reserve(400);
  bool first = true;
  for (const Column& c : columns()) {
    if (!written(c, layout)) continue;
    if (!first) line += ',';
    first = false;
    switch (c.kind) {
      case Kind::kText:
        line += row.*(c.text);
        break;
      case Kind::kReal:
        appendShortest(line, row.*(c.real));
        break;
      case Kind::kInteger:
        appendInteger(line, row.*(c.integer));
        break;
      case Kind::kFlag:
        line += (row.*(c.flag)) ? '1' : '0';
        break;
    }
  }
  return line;
}

void writeTimeseriesRow(std::ostream& out, const TimeseriesRow& row, TimeseriesLayout layout) {
  out << formatTimeseriesRow(row, layout) << '\n';
}

std::vector<TimeseriesRow> readTimeseries(std::istream& in, const std::string& source_name) {
  std::string line;
  std::size_t line_number = 0;
  std::vector<TimeseriesRow> rows;
  if (!std::getline(in, line)) fail(source_name, 1, "empty file (no header line)");
  ++line_number;
  stripCarriageReturn(line);
  const std::vector<int> position = mapHeader(line, source_name);
  const std::size_t field_count = splitFields(line).size();

  while (std::getline(in, line)) {
    ++line_number;
    stripCarriageReturn(line);
    if (line.empty()) continue;
    const auto fields = splitFields(line);
    if (fields.size() != field_count) {
      fail(source_name, line_number,
           "expected " + std::to_string(field_count) + " fields, found " +
               std::to_string(fields.size()));
    }
    TimeseriesRow row;
    for (std::size_t i = 0; i < columns().size(); ++i) {
      if (position[i] < 0) continue;
      const Column& c = columns()[i];
      const std::string_view text = fields[static_cast<std::size_t>(position[i])];
      const auto bad = [&](const char* what) {
        fail(source_name, line_number,
             std::string("column '") + c.name + "': " + what + " '" + std::string(text) + "'");
      };
      switch (c.kind) {
        case Kind::kText:
          if (text.empty() && c.required) bad("empty guidance law");
          row.*(c.text) = std::string(text);
          break;
        case Kind::kReal:
          if (text.empty() && c.empty_is_nan) {
            row.*(c.real) = std::numeric_limits<double>::quiet_NaN();
          } else if (!parseReal(text, row.*(c.real))) {
            bad("not a number");
          }
          break;
        case Kind::kInteger:
          if (!parseInteger(text, row.*(c.integer))) bad("not an integer");
          break;
        case Kind::kFlag:
          if (text == "1" || text == "true") {
            row.*(c.flag) = true;
          } else if (text == "0" || text == "false") {
            row.*(c.flag) = false;
          } else {
            bad("not 0 or 1");
          }
          break;
      }
    }
    rows.push_back(std::move(row));
  }
  if (in.bad()) fail(source_name, line_number, "read error");
  return rows;
}

std::vector<TimeseriesRow> readTimeseries(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return readTimeseries(in, path);
}

TimeseriesRow roundTripThroughText(const TimeseriesRow& row) {
  std::istringstream in(timeseriesHeader() + "\n" + formatTimeseriesRow(row) + "\n");
  return readTimeseries(in, "<round trip>").front();
}

std::vector<TimeseriesRow> roundTripThroughText(const std::vector<TimeseriesRow>& rows) {
  std::string text = timeseriesHeader() + "\n";
  for (const TimeseriesRow& row : rows) {
    text += formatTimeseriesRow(row);
    text += '\n';
  }
  std::istringstream in(text);
  return readTimeseries(in, "<round trip>");
}

}  // namespace standoff::record
