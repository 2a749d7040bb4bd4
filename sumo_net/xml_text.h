#pragma once
// Text for the SUMO XML files we write (routes, trips, .sumocfg): SUMO ids and paths may
// contain characters that are special in XML attributes.
#include <string>

namespace standoff::sumo_net {

// `text` with & < > " replaced by their entities, for use inside a double-quoted attribute.
std::string xmlEscaped(const std::string& text);

}  // namespace standoff::sumo_net
