#include "record/buildings.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>

#include "record/csv_fields.h"
#include "record/timeseries.h"

namespace standoff::record {
namespace {

double realField(std::string_view text, const std::string& source, std::size_t line) {
  double value = 0;
  if (!csv::parseNumber(text, value) || !std::isfinite(value))
    csv::fail(source, line, "not a finite number '" + std::string(text) + "'");
  return value;
}

}  // namespace

const std::string& buildingsHeader() {
  static const std::string header = "building,height_m,x,y";
  return header;
}

void writeBuildings(std::ostream& out, const std::vector<BuildingRecord>& buildings) {
  out << buildingsHeader() << '\n';
  for (size_t i = 0; i < buildings.size(); ++i)
    for (const auto& [x, y] : buildings[i].footprint)
      out << i << ',' << formatShortest(buildings[i].height_m) << ',' << formatShortest(x) << ','
          << formatShortest(y) << '\n';
}

std::vector<BuildingRecord> readBuildings(std::istream& in, const std::string& source) {
  std::vector<BuildingRecord> buildings;
  const auto close = [&](std::size_t at) {
    if (!buildings.empty() && buildings.back().footprint.size() < 3)
      csv::fail(source, at,
                "building " + std::to_string(buildings.size() - 1) + " has fewer than 3 vertices");
  };
  const std::size_t last = csv::readRows<4>(
      in, source, buildingsHeader(), [&](const std::string_view* f, std::size_t number) {
        const double index = realField(f[0], source, number);
        if (index == static_cast<double>(buildings.size())) {
          close(number);
          buildings.emplace_back();
          buildings.back().height_m = realField(f[1], source, number);
        } else if (buildings.empty() || index != static_cast<double>(buildings.size() - 1)) {
          csv::fail(source, number, "building " + std::string(f[0]) + " out of order");
        }
        buildings.back().footprint.emplace_back(realField(f[2], source, number),
                                                realField(f[3], source, number));
      });
  close(last);
  return buildings;
}

std::vector<BuildingRecord> readBuildings(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return readBuildings(in, path);
}

}  // namespace standoff::record
