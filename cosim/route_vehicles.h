#pragma once
// What a SUMO route (or additional) file declares about one vehicle id: standoff reads it before
// starting SUMO, so that `--target ID` is known to exist, a flow's id is turned into its first
// vehicle, and the wait for the departure has a bound.
#include <optional>
#include <string>
#include <vector>

namespace standoff::cosim {

struct DeclaredVehicle {
  enum class Kind { Vehicle, Trip, Flow } kind = Kind::Vehicle;
  std::string file;                // where it is declared
  std::optional<double> depart_s;  // depart= (vehicle, trip) or begin= (flow), when numeric
};

// The declaration of `id` among the <vehicle>, <trip> and <flow> elements of `files` (.xml or
// .xml.gz), or nullopt. Throws std::runtime_error naming a file that cannot be read as XML.
std::optional<DeclaredVehicle> findDeclaredVehicle(const std::vector<std::string>& files,
                                                   const std::string& id);

// The id SUMO gives the first vehicle of flow `flow_id` (checked on SUMO 1.15: F.0, F.1, ...).
std::string firstFlowVehicle(const std::string& flow_id);

}  // namespace standoff::cosim
