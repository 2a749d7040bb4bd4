#pragma once
// Vehicle-class access of a lane from its SUMO `allow` / `disallow` attributes.
#include <string_view>

namespace standoff::sumo_net {

// Same rule as SUMO's parseVehicleClasses: neither attribute (or both empty) = every class;
// a non-empty `allow` wins over `disallow`; "all" in either list means every class.
// Null pointers mean "attribute absent".
bool passengerAllowed(const char* allow, const char* disallow);

// True if the space-separated SUMO class list names `vclass` or "all".
bool vClassListContains(std::string_view list, std::string_view vclass);

}  // namespace standoff::sumo_net
