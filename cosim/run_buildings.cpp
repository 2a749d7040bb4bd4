#include "cosim/run_buildings.h"

#include <filesystem>

#include "cosim/errors.h"
#include "sumo_net/buildings.h"

namespace standoff::cosim {
namespace {

// The generated blocks are the network's city, not the run's draw: every run on one network
// meets the same buildings.
constexpr uint64_t kBlockSeed = 0x5eed0b10c5;

}  // namespace

RunBuildings runBuildings(const ChaseRequest& r, const ResolvedInputs& in,
                          const std::string& osm_cache_dir) {
  RunBuildings out;
  if (!r.scenario.radar.occlusion) return out;
  if (!in.network)
    throw InputError(
        "radar.occlusion needs a road network to place the buildings on (give --net with "
        "--trajectory or --traci, or use --osm or --sumocfg)");
  const double default_height = r.scenario.radar.building_height_m;
  std::vector<tracking::Building> buildings;
  try {
    if (!r.osm.empty()) {
      const std::string cache = osm_cache_dir.empty()
                                    ? (std::filesystem::path(r.out_dir) / "sumo").string()
                                    : osm_cache_dir;
      buildings = sumo_net::readBuildings(sumo_net::convertOsmBuildings(r.osm, in.net_path, cache),
                                          default_height);
      out.source = "osm";
    } else if (!r.sumocfg.empty()) {
      for (const std::string& file : in.user_additionals) {
        std::vector<tracking::Building> some = sumo_net::readBuildings(file, default_height);
        buildings.insert(buildings.end(), std::make_move_iterator(some.begin()),
                         std::make_move_iterator(some.end()));
      }
      out.source = "sumocfg";
    }
  } catch (const std::exception& e) {
    throw InputError(std::string(r.osm.empty() ? "--sumocfg " : "--osm ") + e.what());
  }
  if (buildings.empty()) {
    buildings = sumo_net::generateBlocks(*in.network, kBlockSeed);
    out.note = "radar.occlusion: " +
               std::string(out.source.empty() ? "the network comes without buildings"
                                              : "no building polygons in the inputs") +
               "; generated " + std::to_string(buildings.size()) +
               " blocks between its roads (8-30 m high)";
    out.source = "generated";
  }
  out.map = std::make_shared<const tracking::BuildingMap>(std::move(buildings));
  return out;
}

}  // namespace standoff::cosim
