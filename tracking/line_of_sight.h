#pragma once
// Buildings that hide the car from a radar: each one a footprint polygon (network coordinates,
// m) extruded to a height, and the question a look asks of them, "does the straight line from the
// aircraft at its altitude to the car pass through one?". Plain geometry: where the buildings
// come from (OSM, a SUMO polygon file, generated blocks) is sumo_net's business.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace standoff::tracking {

struct Building {
  std::vector<Eigen::Vector2d> footprint;  // a simple polygon, either orientation, not closed
  double height_m = 10.0;
};

// The buildings of a run, with a uniform grid over their bounding boxes so that a look only
// tests the buildings near its line (a 500 m line on a city of thousands of buildings meets a
// few dozen). Built once; blocks() does not allocate. Not for concurrent looks from several
// threads (it stamps the buildings a look has tested).
class BuildingMap {
 public:
  // Every building must pass validateBuilding (at least a point, so the boxes exist).
  explicit BuildingMap(std::vector<Building> buildings, double cell_m = 50.0);

  // True when the segment from (from, from_height) to (to, to_height) passes below the roof of
  // a building it crosses: inside a footprint the line's height, which varies linearly along
  // it, is lower than the building's height somewhere.
  bool blocks(const Eigen::Vector2d& from, double from_height, const Eigen::Vector2d& to,
              double to_height) const;

  size_t size() const { return buildings_.size(); }
  const std::vector<Building>& buildings() const { return buildings_; }

 private:
  bool blockedBy(const Building& b, const Eigen::Vector2d& from, double from_height,
                 const Eigen::Vector2d& to, double to_height) const;

  std::vector<Building> buildings_;
  std::vector<Eigen::Vector4d> boxes_;  // xmin, ymin, xmax, ymax per building
  double cell_m_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int columns_ = 0, rows_ = 0;
  // cells_[row * columns_ + column]: the buildings whose box touches the cell.
  std::vector<std::vector<int>> cells_;
  mutable std::vector<int> seen_;  // the stamp of the last look that tested each building
  mutable int stamp_ = 0;
};

// Empty when the building is usable, else why not (for the loaders' messages).
std::string validateBuilding(const Building& b);

}  // namespace standoff::tracking
