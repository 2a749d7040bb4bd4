#include "app/scenario_name.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "common/resources.h"

namespace standoff::app {
namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string resolveScenarioArgument(const std::string& config, const std::string& option) {
  std::error_code ec;
  if (config.empty() || fs::exists(config, ec) || config.find('/') != std::string::npos ||
      endsWith(config, ".yaml") || endsWith(config, ".yml"))
    return config;
  const std::string dir = common::resourceDir().empty() ? "" : common::resourceDir() + "/config";
  const fs::path shipped = fs::path(dir) / (config + ".yaml");
  if (!dir.empty() && fs::is_regular_file(shipped, ec)) return shipped.string();
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument(option + " " + config +
                              ": no such file, and no shipped scenario of that name (shipped: " +
                              (list.empty() ? "none found" : list) + ")");
}

}  // namespace standoff::app
