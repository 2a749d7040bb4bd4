#include "sumo_net/lane_access.h"

namespace standoff::sumo_net {

bool vClassListContains(std::string_view list, std::string_view vclass) {
  size_t pos = 0;
  while (pos < list.size()) {
    const size_t start = list.find_first_not_of(" \t\n\r", pos);
    if (start == std::string_view::npos) break;
    size_t end = list.find_first_of(" \t\n\r", start);
    if (end == std::string_view::npos) end = list.size();
    const std::string_view token = list.substr(start, end - start);
    if (token == vclass || token == "all") return true;
    pos = end;
  }
  return false;
}

bool passengerAllowed(const char* allow, const char* disallow) {
  const std::string_view allowed = allow != nullptr ? allow : "";
  const std::string_view disallowed = disallow != nullptr ? disallow : "";
  if (allowed.find_first_not_of(" \t\n\r") != std::string_view::npos)
    return vClassListContains(allowed, "passenger");
  return !vClassListContains(disallowed, "passenger");
}

}  // namespace standoff::sumo_net
