#include "cosim/route_vehicles.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <tinyxml2.h>

#include "sumo_net/file_bytes.h"

namespace standoff::cosim {
namespace {

std::optional<double> number(const char* text) {
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;  // "now", "triggered", ...
  return v;
}

std::optional<DeclaredVehicle> search(const tinyxml2::XMLElement* parent, const std::string& id,
                                      const std::string& file) {
  for (const auto* e = parent->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const char* name = e->Name();
    const char* eid = e->Attribute("id");
    if (eid != nullptr && id == eid) {
      if (std::strcmp(name, "vehicle") == 0 || std::strcmp(name, "trip") == 0) {
        DeclaredVehicle d;
        d.kind = std::strcmp(name, "trip") == 0 ? DeclaredVehicle::Kind::Trip
                                                : DeclaredVehicle::Kind::Vehicle;
        d.file = file;
        d.depart_s = number(e->Attribute("depart"));
        return d;
      }
      if (std::strcmp(name, "flow") == 0) {
        DeclaredVehicle d;
        d.kind = DeclaredVehicle::Kind::Flow;
        d.file = file;
        d.depart_s = e->Attribute("begin") ? number(e->Attribute("begin")) : 0.0;
        return d;
      }
    }
    // Vehicles are usually top-level, but SUMO also reads them nested (e.g. in an <additional>
    // file's <routes>); their own children (stops, params) are no declarations.
    if (std::strcmp(name, "vehicle") != 0 && std::strcmp(name, "flow") != 0 &&
        std::strcmp(name, "trip") != 0)
      if (auto found = search(e, id, file)) return found;
  }
  return std::nullopt;
}

}  // namespace

std::optional<DeclaredVehicle> findDeclaredVehicle(const std::vector<std::string>& files,
                                                   const std::string& id) {
  for (const auto& file : files) {
    const std::string xml = sumo_net::readPossiblyGzippedFile(file, "route file");
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw std::runtime_error(file + ": not a readable XML file (" + std::string(doc.ErrorStr()) +
                               ")");
    if (const auto* root = doc.RootElement())
      if (auto found = search(root, id, file)) return found;
  }
  return std::nullopt;
}

std::string firstFlowVehicle(const std::string& flow_id) { return flow_id + ".0"; }

}  // namespace standoff::cosim
