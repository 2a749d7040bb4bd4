#pragma once
// The files a user's .sumocfg names (net, routes, additionals), resolved against its folder.
#include <string>
#include <vector>

namespace standoff::cosim {

struct SumoConfigFiles {
  std::string net;
  std::vector<std::string> routes;
  std::vector<std::string> additionals;
};

// Throws std::runtime_error naming the file when it is missing, not XML or not a SUMO config.
SumoConfigFiles readSumoConfig(const std::string& path);

}  // namespace standoff::cosim
