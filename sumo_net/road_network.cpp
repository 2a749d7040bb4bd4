#include "sumo_net/road_network.h"

#include <expat.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include "sumo_net/file_bytes.h"
#include "sumo_net/lane_access.h"
#include "sumo_net/shape_text.h"

namespace standoff::sumo_net {
namespace {

constexpr const char* kWhat = "road network";

// An element's attributes as expat hands them over: name, value, name, value, ..., null.
class Attributes {
 public:
  explicit Attributes(const XML_Char** pairs) : pairs_(pairs) {}
  const char* get(const char* name) const {
    for (const XML_Char** p = pairs_; *p != nullptr; p += 2)
      if (std::strcmp(*p, name) == 0) return p[1];
    return nullptr;
  }

 private:
  const XML_Char** pairs_;
};

// Streams the network through expat: each element is read as its start tag arrives, so no
// document tree is built (a city's network is tens of MB of XML, its DOM several times that).
// Only the elements below are read: <location>, <edge> with its <lane>s, <junction> (not the
// internal ones) and <connection>, all children of the root <net>.
class NetParser {
 public:
  explicit NetParser(std::string path) : path_(std::move(path)) { net_.path = path_; }

  RoadNetwork parse(const std::string& xml) {
    reserveFor(xml);
    const std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(
        XML_ParserCreate(nullptr), &XML_ParserFree);
    if (!parser) throw error("cannot be read: out of memory for the XML parser");
    parser_ = parser.get();
    XML_SetUserData(parser_, this);
    XML_SetElementHandler(parser_, &NetParser::onStart, &NetParser::onEnd);
    // Fed in pieces: XML_Parse takes an int length.
    constexpr size_t kPiece = size_t{1} << 24;
    for (size_t at = 0;;) {
      const size_t n = std::min(kPiece, xml.size() - at);
      const bool last = at + n == xml.size();
      const XML_Status status = XML_Parse(parser_, xml.data() + at, static_cast<int>(n), last);
      if (failure_) throw *failure_;  // ours, stopped the parser
      if (status != XML_STATUS_OK)
        throw error(std::string("is not valid XML: ") + XML_ErrorString(XML_GetErrorCode(parser_)) +
                    " (line " + std::to_string(XML_GetCurrentLineNumber(parser_)) + ")");
      at += n;
      if (last) break;
    }
    if (!seen_root_)
      throw error("is XML but not a SUMO network (root element <none>, expected <net>)");
    if (net_.edges.empty()) throw error("is a SUMO network without any <edge>");
    return std::move(net_);
  }

 private:
  static void XMLCALL onStart(void* self, const XML_Char* name, const XML_Char** attributes) {
    static_cast<NetParser*>(self)->start(name, Attributes(attributes));
  }
  static void XMLCALL onEnd(void* self, const XML_Char*) {
    auto* parser = static_cast<NetParser*>(self);
    if (parser->depth_ == 2) parser->in_edge_ = false;
    --parser->depth_;
  }

  // Exceptions must not cross expat's C frames: the first one is kept, the parser stopped, and
  // parse() throws it.
  void start(const char* name, const Attributes& a) {
    ++depth_;
    if (failure_) return;
    try {
      if (depth_ == 1) {
        if (std::strcmp(name, "net") != 0)
          throw error("is XML but not a SUMO network (root element <" + std::string(name) +
                      ">, expected <net>)");
        seen_root_ = true;
      } else if (depth_ == 2) {
        if (std::strcmp(name, "location") == 0) {
          readLocation(a);
        } else if (std::strcmp(name, "edge") == 0) {
          net_.edges.push_back(readEdge(a));
          in_edge_ = true;
        } else if (std::strcmp(name, "junction") == 0) {
          const char* type = a.get("type");
          if (type == nullptr || std::strcmp(type, "internal") != 0)
            net_.junctions.push_back(readJunction(a));
        } else if (std::strcmp(name, "connection") == 0) {
          net_.connections.push_back(readConnection(a));
        }
      } else if (depth_ == 3 && in_edge_ && std::strcmp(name, "lane") == 0) {
        addLane(net_.edges.back(), a);
      }
    } catch (const std::runtime_error& e) {
      failure_ = e;
      XML_StopParser(parser_, XML_FALSE);
    }
  }

  // A city's network has tens of thousands of edges and connections: growing the vectors by
  // doubling moved every Edge (its lanes and shapes) about twice. Counting the tags is a scan of
  // the text, far cheaper than the moves.
  void reserveFor(const std::string& xml) {
    auto count = [&xml](const char* tag) {
      size_t n = 0;
      for (size_t at = xml.find(tag); at != std::string::npos; at = xml.find(tag, at + 1)) ++n;
      return n;
    };
    net_.edges.reserve(count("<edge "));
    net_.junctions.reserve(count("<junction "));
    net_.connections.reserve(count("<connection "));
  }

  std::runtime_error error(const std::string& problem) const {
    return std::runtime_error(std::string(kWhat) + " '" + path_ + "': " + problem);
  }

  std::string where(const char* element) const {
    return "<" + std::string(element) + "> on line " +
           std::to_string(XML_GetCurrentLineNumber(parser_));
  }

  std::string required(const Attributes& a, const char* element, const char* attribute) const {
    const char* value = a.get(attribute);
    if (value == nullptr) throw error(where(element) + " lacks the attribute '" + attribute + "'");
    return value;
  }

  double number(const Attributes& a, const char* element, const char* attribute,
                double fallback) const {
    const char* text = a.get(attribute);
    if (text == nullptr) return fallback;
    double value = 0;
    if (!parseNumber(text, &value)) throw bad(element, attribute, text);
    return value;
  }

  std::runtime_error bad(const char* element, const char* attribute, const char* text) const {
    return error(where(element) + " has a malformed " + attribute + "=\"" + text + "\"");
  }

  void readLocation(const Attributes& a) {
    const char* text = a.get("convBoundary");
    if (text != nullptr && !parseBoundary(text, &net_.boundary_m))
      throw bad("location", "convBoundary", text);
    NetworkLocation& location = net_.location;
    if (const char* offset = a.get("netOffset")) {
      std::vector<Eigen::Vector2d> point;
      if (!parseShape(offset, &point) || point.size() != 1)
        throw bad("location", "netOffset", offset);
      location.net_offset = point.front();
    }
    if (const char* orig = a.get("origBoundary")) {
      std::array<double, 4> boundary{};
      if (!parseBoundary(orig, &boundary)) throw bad("location", "origBoundary", orig);
      location.orig_boundary.assign(boundary.begin(), boundary.end());
    }
    if (const char* proj = a.get("projParameter")) location.proj_parameter = proj;
  }

  Edge readEdge(const Attributes& a) const {
    Edge edge;
    edge.id = required(a, "edge", "id");
    if (const char* type = a.get("type")) edge.type = type;
    edge.priority = static_cast<int>(number(a, "edge", "priority", -1));
    const char* function = a.get("function");
    if (function != nullptr) edge.function = function;
    if (const char* from = a.get("from")) edge.from_junction = from;
    if (const char* to = a.get("to")) edge.to_junction = to;
    // Crossings and walking areas are junction-internal pedestrian areas, also with ':' ids.
    edge.internal = (!edge.id.empty() && edge.id[0] == ':') ||
                    (function != nullptr && (std::strcmp(function, "internal") == 0 ||
                                             std::strcmp(function, "crossing") == 0 ||
                                             std::strcmp(function, "walkingarea") == 0));
    return edge;
  }

  void addLane(Edge& edge, const Attributes& a) const {
    Lane lane;
    lane.id = required(a, "lane", "id");
    const std::string shape = required(a, "lane", "shape");
    if (!parseShape(shape, &lane.shape)) throw bad("lane", "shape", shape.c_str());
    lane.width_m = number(a, "lane", "width", 3.2);  // SUMO's default lane width
    lane.speed_mps = number(a, "lane", "speed", 13.89);
    lane.passenger_allowed = passengerAllowed(a.get("allow"), a.get("disallow"));
    if (edge.lanes.empty()) edge.length_m = number(a, "lane", "length", 0);
    edge.speed_mps = edge.lanes.empty() ? lane.speed_mps : std::max(edge.speed_mps, lane.speed_mps);
    edge.passenger_allowed = edge.passenger_allowed || lane.passenger_allowed;
    edge.lanes.push_back(std::move(lane));
  }

  Connection readConnection(const Attributes& a) const {
    Connection connection;
    connection.from = required(a, "connection", "from");
    connection.to = required(a, "connection", "to");
    connection.from_lane = static_cast<int>(number(a, "connection", "fromLane", 0));
    connection.to_lane = static_cast<int>(number(a, "connection", "toLane", 0));
    if (const char* via = a.get("via")) connection.via = via;
    if (const char* state = a.get("state"); state && state[0] != '\0') connection.state = state[0];
    if (const char* tl = a.get("tl")) {
      connection.tl = tl;
      connection.link_index = static_cast<int>(number(a, "connection", "linkIndex", -1));
    }
    return connection;
  }

  Junction readJunction(const Attributes& a) const {
    Junction junction;
    junction.id = required(a, "junction", "id");
    if (const char* type = a.get("type")) junction.type = type;
    junction.position = {number(a, "junction", "x", 0), number(a, "junction", "y", 0)};
    if (const char* shape = a.get("shape")) {
      if (!parseShape(shape, &junction.shape)) throw bad("junction", "shape", shape);
    }
    return junction;
  }

  std::string path_;
  RoadNetwork net_;
  XML_Parser parser_ = nullptr;
  std::optional<std::runtime_error> failure_;
  int depth_ = 0;
  bool seen_root_ = false;
  bool in_edge_ = false;
};

}  // namespace

bool NetworkLocation::geoReferenced() const {
  const auto first = proj_parameter.find_first_not_of(' ');
  return first != std::string::npos && proj_parameter[first] == '+';
}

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
