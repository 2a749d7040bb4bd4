#pragma once
// --config takes a YAML file or the name of a scenario standoff ships (share/standoff/config/:
// `--config paper` is config/paper.yaml of the source tree), as SUMO's tools take their
// bundled presets by name.
#include <string>

namespace standoff::app {

// `config` itself when it names a file (or looks like a path: a '/' or a .yaml / .yml ending);
// otherwise the shipped scenario of that name when there is one. Throws std::invalid_argument
// naming the option and the shipped names when it is neither.
std::string resolveScenarioArgument(const std::string& config, const std::string& option);

}  // namespace standoff::app
