#include "cosim/sumocfg.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

// The options standoff reads, each with the names SUMO accepts for it (`sumo --help`, and the
// synonyms SUMO registers: -n/--net, -r/--routes, -a/--additional, -b, -e).
const std::map<std::string, std::string>& canonicalNames() {
  static const std::map<std::string, std::string> names{
      {"net-file", "net-file"},
      {"net", "net-file"},
      {"n", "net-file"},
      {"route-files", "route-files"},
      {"routes", "route-files"},
      {"r", "route-files"},
      {"additional-files", "additional-files"},
      {"additional", "additional-files"},
      {"a", "additional-files"},
      {"begin", "begin"},
      {"b", "begin"},
      {"end", "end"},
      {"e", "end"},
      {"step-length", "step-length"},
  };
  return names;
}

struct Option {
  std::string value;
  std::string spelled;  // the element name the user wrote
  int line = 0;
};

// SUMO's OptionsLoader takes every element with a `value` attribute as an option, at any depth:
// the groups (<input>, <time>, ...) are only for readers.
void collect(const tinyxml2::XMLElement* element, const std::string& path,
             std::map<std::string, Option>& found) {
  for (const auto* child = element->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    const char* value = child->Attribute("value");
    const auto known = canonicalNames().find(child->Name());
    if (value != nullptr && known != canonicalNames().end()) {
      const auto [at, inserted] =
          found.emplace(known->second, Option{value, child->Name(), child->GetLineNum()});
      if (!inserted)
        throw std::runtime_error(path + ": option '" + known->second + "' is set twice (<" +
                                 at->second.spelled + "> on line " +
                                 std::to_string(at->second.line) + " and <" + child->Name() +
                                 "> on line " + std::to_string(child->GetLineNum()) + ")");
    }
    collect(child, path, found);
  }
}

std::vector<std::string> splitList(const std::string& value, const fs::path& base) {
  std::vector<std::string> out;
  std::string text(value);
  for (char& c : text)
    if (c == ',') c = ' ';
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    const fs::path p(item);
    out.push_back((p.is_absolute() ? p : base / p).lexically_normal().string());
  }
  return out;
}

std::optional<double> timeOption(const std::map<std::string, Option>& found, const char* name,
                                 const std::string& path) {
  const auto it = found.find(name);
  if (it == found.end()) return std::nullopt;
  const std::string& text = it->second.value;
  char* end = nullptr;
  const double t = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(t))
    throw std::runtime_error(path + ": <" + it->second.spelled + " value=\"" + text +
                             "\"> is not a time in seconds");
  return t;
}

void requireFiles(const std::vector<std::string>& files, const char* option,
                  const std::string& path) {
  for (const auto& f : files)
    if (!fs::is_regular_file(f))
      throw std::runtime_error(path + ": " + option + " " + f + ": no such file");
}

}  // namespace

SumoConfigFiles readSumoConfig(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw std::runtime_error(path + ": no such SUMO configuration file");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(path + ": not a readable XML file (" + std::string(doc.ErrorStr()) +
                             ")");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) throw std::runtime_error(path + ": not a SUMO configuration (no root element)");
  std::map<std::string, Option> found;
  collect(root, path, found);

  const auto base = fs::absolute(path).parent_path();
  const auto list = [&](const char* name) {
    const auto it = found.find(name);
    return it == found.end() ? std::vector<std::string>{} : splitList(it->second.value, base);
  };
  SumoConfigFiles files;
  const auto nets = list("net-file");
  if (nets.empty()) throw std::runtime_error(path + ": the configuration names no <net-file>");
  if (nets.size() > 1) throw std::runtime_error(path + ": <net-file> names more than one network");
  files.net = nets.front();
  files.routes = list("route-files");
  files.additionals = list("additional-files");
  requireFiles(nets, "net-file", path);
  requireFiles(files.additionals, "additional-files", path);
  requireFiles(files.routes, "route-files", path);
  files.begin_s = timeOption(found, "begin", path);
  files.end_s = timeOption(found, "end", path);
  if (files.end_s && *files.end_s < 0) files.end_s.reset();  // SUMO's -1: no end
  files.step_length_s = timeOption(found, "step-length", path);
  if (files.step_length_s && !(*files.step_length_s > 0))
    throw std::runtime_error(path + ": <step-length> must be a positive number of seconds");
  if (files.begin_s && files.end_s && *files.end_s <= *files.begin_s)
    throw std::runtime_error(path + ": <end> must come after <begin>");
  return files;
}

}  // namespace standoff::cosim
