#pragma once
// A user's .sumocfg read as SUMO reads it: any root element, options grouped (<input><net-file
// value=.../></input>) or directly under the root, SUMO's synonyms (net, n, routes, r, ...), file
// lists split at commas or spaces and resolved against the configuration's folder.
#include <optional>
#include <string>
#include <vector>

namespace standoff::cosim {

struct SumoConfigFiles {
  std::string net;
  std::vector<std::string> routes;       // route-files, in order
  std::vector<std::string> additionals;  // additional-files, in order (loaded before routes)
  // The configuration's own time options, when it sets them.
  std::optional<double> begin_s;
  std::optional<double> end_s;
  std::optional<double> step_length_s;
};

// Throws std::runtime_error naming the file (and the option) when the configuration is missing,
// not XML, names no network, sets an option twice, has a malformed time, or names a file that
// does not exist.
SumoConfigFiles readSumoConfig(const std::string& path);

}  // namespace standoff::cosim
