#pragma once
// Where a run's buildings come from, as tracking's plain geometry (tracking/line_of_sight.h):
// SUMO polygon files (a .sumocfg's additional files, polyconvert's output of an OSM file), or
// blocks generated between the roads of a network that has none (the bundled one).
#include <cstdint>
#include <string>
#include <vector>

#include "sumo_net/road_network.h"
#include "tracking/line_of_sight.h"

namespace standoff::sumo_net {

// The metres per storey when a building gives its height only as OSM's building:levels.
inline constexpr double kStoreyHeightM = 3.0;

// The buildings among a SUMO additional file's <poly> elements: those whose type is "building"
// or starts with "building" ("building.yes", "building.residential" from polyconvert's
// --osm.keep-full-type). The height is the <param key="height"> (metres; OSM's "12 m" form is
// read too), else kStoreyHeightM x <param key="building:levels">, else default_height_m. Files
// without polygons give none. Throws std::runtime_error naming the file and the element when
// the file is not XML or a building's shape or height cannot be read.
std::vector<tracking::Building> readBuildings(const std::string& path, double default_height_m);

// Converts an OSM file's buildings to a SUMO polygon file with polyconvert (SUMO's
// osmPolyconvert typemap, every OSM tag kept as a param, onto `net_path`'s coordinates) into
// <cache_dir>/osm-<hash>.poly.xml, <hash> of the OSM and network bytes; a second call with the
// same content does not convert again. Throws std::runtime_error naming the file (and quoting
// polyconvert's last error line) when it fails.
std::string convertOsmBuildings(const std::string& osm_path, const std::string& net_path,
                                const std::string& cache_dir);

// Blocks for a network without buildings: on a grid of `pitch_m` over the network's boundary,
// a square of side `side_m` wherever it keeps `clearance_m` from every lane's centre line (so no
// building stands on a road), its height drawn uniformly in [min_height_m, max_height_m] from
// `seed`. The same network and seed give the same blocks.
struct BlockOptions {
  double pitch_m = 45.0;
  double side_m = 25.0;
  double clearance_m = 8.0;  // from a lane's edge: half a lane width is added per lane
  double min_height_m = 8.0;
  double max_height_m = 30.0;
};
std::vector<tracking::Building> generateBlocks(const RoadNetwork& network, uint64_t seed,
                                               const BlockOptions& options = {});

}  // namespace standoff::sumo_net
