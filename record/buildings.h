#pragma once
// DIR/buildings.csv: the buildings of a run with radar.occlusion, for the video (live, or
// redrawn later by `standoff render`) and for the user's own analysis. Header
// building,height_m,x,y: one row per footprint vertex (SUMO network coordinates, m), the
// building's 0-based index and height repeated on each. Doubles in shortest round-trip form.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace standoff::record {

struct BuildingRecord {
  double height_m = 0;
  std::vector<std::pair<double, double>> footprint;  // (x, y) vertices, m
};

const std::string& buildingsHeader();
void writeBuildings(std::ostream& out, const std::vector<BuildingRecord>& buildings);

// Throws std::runtime_error("path:line: what is wrong") on a missing file or malformed content
// (a building whose rows are not consecutive, or with fewer than 3 vertices).
std::vector<BuildingRecord> readBuildings(std::istream& in, const std::string& source_name);
std::vector<BuildingRecord> readBuildings(const std::string& path);

}  // namespace standoff::record
