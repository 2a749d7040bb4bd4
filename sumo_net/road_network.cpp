#include "sumo_net/road_network.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <tinyxml2.h>

#include "sumo_net/file_bytes.h"
#include "sumo_net/lane_access.h"
#include "sumo_net/shape_text.h"

namespace standoff::sumo_net {
namespace {

constexpr const char* kWhat = "road network";

class NetParser {
 public:
  explicit NetParser(std::string path) : path_(std::move(path)) {}

  RoadNetwork parse(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
      throw error(std::string("is not valid XML: ") + doc.ErrorStr());
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (root == nullptr || std::strcmp(root->Name(), "net") != 0) {
      const std::string found = root != nullptr ? root->Name() : "none";
      throw error("is XML but not a SUMO network (root element <" + found + ">, expected <net>)");
    }
    RoadNetwork net;
    net.path = path_;
    reserveFor(*root, &net);
    for (const auto* child = root->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      const char* name = child->Name();
      if (std::strcmp(name, "location") == 0) {
        readLocation(*child, &net);
      } else if (std::strcmp(name, "edge") == 0) {
        net.edges.push_back(readEdge(*child));
      } else if (std::strcmp(name, "junction") == 0) {
        const char* type = child->Attribute("type");
        if (type == nullptr || std::strcmp(type, "internal") != 0)
          net.junctions.push_back(readJunction(*child));
      } else if (std::strcmp(name, "connection") == 0) {
        net.connections.push_back(readConnection(*child));
      }
    }
    if (net.edges.empty()) throw error("is a SUMO network without any <edge>");
    return net;
  }

 private:
  // A city's network has tens of thousands of edges and connections: growing the vectors by
  // doubling moved every Edge (its lanes and shapes) about twice.
  static void reserveFor(const tinyxml2::XMLElement& root, RoadNetwork* net) {
    size_t edges = 0, junctions = 0, connections = 0;
    for (const auto* child = root.FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      const char* name = child->Name();
      edges += std::strcmp(name, "edge") == 0;
      junctions += std::strcmp(name, "junction") == 0;
      connections += std::strcmp(name, "connection") == 0;
    }
    net->edges.reserve(edges);
    net->junctions.reserve(junctions);
    net->connections.reserve(connections);
  }

  std::runtime_error error(const std::string& problem) const {
    return std::runtime_error(std::string(kWhat) + " '" + path_ + "': " + problem);
  }

  std::string required(const tinyxml2::XMLElement& element, const char* attribute) const {
    const char* value = element.Attribute(attribute);
    if (value == nullptr)
      throw error("<" + std::string(element.Name()) + "> on line " +
                  std::to_string(element.GetLineNum()) + " lacks the attribute '" + attribute +
                  "'");
    return value;
  }

  double number(const tinyxml2::XMLElement& element, const char* attribute, double fallback) const {
    const char* text = element.Attribute(attribute);
    if (text == nullptr) return fallback;
    double value = 0;
    if (!parseNumber(text, &value)) throw bad(element, attribute, text);
    return value;
  }

  std::runtime_error bad(const tinyxml2::XMLElement& element, const char* attribute,
                         const char* text) const {
    return error("<" + std::string(element.Name()) + "> on line " +
                 std::to_string(element.GetLineNum()) + " has a malformed " + attribute + "=\"" +
                 text + "\"");
  }

  void readLocation(const tinyxml2::XMLElement& location, RoadNetwork* net) const {
    const char* text = location.Attribute("convBoundary");
    if (text != nullptr && !parseBoundary(text, &net->boundary_m))
      throw bad(location, "convBoundary", text);
  }

  Edge readEdge(const tinyxml2::XMLElement& element) const {
    Edge edge;
    edge.id = required(element, "id");
    if (const char* type = element.Attribute("type")) edge.type = type;
    edge.priority = static_cast<int>(number(element, "priority", -1));
    const char* function = element.Attribute("function");
    if (function != nullptr) edge.function = function;
    if (const char* from = element.Attribute("from")) edge.from_junction = from;
    if (const char* to = element.Attribute("to")) edge.to_junction = to;
    // Crossings and walking areas are junction-internal pedestrian areas, also with ':' ids.
    edge.internal = (!edge.id.empty() && edge.id[0] == ':') ||
                    (function != nullptr && (std::strcmp(function, "internal") == 0 ||
                                             std::strcmp(function, "crossing") == 0 ||
                                             std::strcmp(function, "walkingarea") == 0));
    for (const auto* lane_element = element.FirstChildElement("lane"); lane_element != nullptr;
         lane_element = lane_element->NextSiblingElement("lane")) {
      Lane lane = readLane(*lane_element);
      if (edge.lanes.empty()) edge.length_m = number(*lane_element, "length", 0);
      edge.speed_mps =
          edge.lanes.empty() ? lane.speed_mps : std::max(edge.speed_mps, lane.speed_mps);
      edge.passenger_allowed = edge.passenger_allowed || lane.passenger_allowed;
      edge.lanes.push_back(std::move(lane));
    }
    return edge;
  }

  Lane readLane(const tinyxml2::XMLElement& element) const {
    Lane lane;
    lane.id = required(element, "id");
    const std::string shape = required(element, "shape");
    if (!parseShape(shape, &lane.shape)) throw bad(element, "shape", shape.c_str());
    lane.width_m = number(element, "width", 3.2);  // SUMO's default lane width
    lane.speed_mps = number(element, "speed", 13.89);
    lane.passenger_allowed =
        passengerAllowed(element.Attribute("allow"), element.Attribute("disallow"));
    return lane;
  }

  Connection readConnection(const tinyxml2::XMLElement& element) const {
    Connection connection;
    connection.from = required(element, "from");
    connection.to = required(element, "to");
    connection.from_lane = static_cast<int>(number(element, "fromLane", 0));
    connection.to_lane = static_cast<int>(number(element, "toLane", 0));
    if (const char* via = element.Attribute("via")) connection.via = via;
    return connection;
  }

  Junction readJunction(const tinyxml2::XMLElement& element) const {
    Junction junction;
    junction.id = required(element, "id");
    if (const char* type = element.Attribute("type")) junction.type = type;
    junction.position = {number(element, "x", 0), number(element, "y", 0)};
    if (const char* shape = element.Attribute("shape")) {
      if (!parseShape(shape, &junction.shape)) throw bad(element, "shape", shape);
    }
    return junction;
  }

  std::string path_;
};

}  // namespace

int RoadNetwork::nonInternalEdgeCount() const {
  int count = 0;
  for (const Edge& edge : edges) count += edge.internal ? 0 : 1;
  return count;
}

std::vector<const Edge*> RoadNetwork::passengerEdges() const {
  std::vector<const Edge*> result;
  for (const Edge& edge : edges)
    if (!edge.internal && edge.passenger_allowed) result.push_back(&edge);
  return result;
}

RoadNetwork loadRoadNetwork(const std::string& path) {
  const std::string xml = readPossiblyGzippedFile(path, kWhat);
  return NetParser(path).parse(xml);
}

}  // namespace standoff::sumo_net
