#include "cosim/sumocfg.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>

namespace standoff::cosim {
namespace {

std::vector<std::string> splitList(const char* value, const std::filesystem::path& base) {
  std::vector<std::string> out;
  if (!value) return out;
  std::string text(value);
  for (char& c : text)
    if (c == ',') c = ' ';
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    std::filesystem::path p(item);
    out.push_back((p.is_absolute() ? p : base / p).lexically_normal().string());
  }
  return out;
}

const char* inputValue(const tinyxml2::XMLElement* input, const char* name) {
  const tinyxml2::XMLElement* e = input ? input->FirstChildElement(name) : nullptr;
  return e ? e->Attribute("value") : nullptr;
}

}  // namespace

SumoConfigFiles readSumoConfig(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no such SUMO configuration file");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(path + ": not a readable XML file (" + std::string(doc.ErrorStr()) +
                             ")");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "configuration")
    throw std::runtime_error(path + ": not a SUMO configuration (no <configuration> root)");
  const auto base = std::filesystem::absolute(path).parent_path();
  const tinyxml2::XMLElement* input = root->FirstChildElement("input");
  SumoConfigFiles files;
  const auto nets = splitList(inputValue(input, "net-file"), base);
  if (nets.empty()) throw std::runtime_error(path + ": the configuration names no <net-file>");
  files.net = nets.front();
  files.routes = splitList(inputValue(input, "route-files"), base);
  files.additionals = splitList(inputValue(input, "additional-files"), base);
  return files;
}

}  // namespace standoff::cosim
