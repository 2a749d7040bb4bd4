#include "sumo_net/buildings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include <tinyxml2.h>

#include "common/atomic_file.h"
#include "sumo_net/file_bytes.h"
#include "sumo_net/osm_import.h"
#include "sumo_net/shape_text.h"
#include "tracking/road_index.h"

namespace standoff::sumo_net {
namespace {

namespace fs = std::filesystem;

std::runtime_error fileError(const std::string& path, const std::string& problem) {
  return std::runtime_error("buildings file '" + path + "': " + problem);
}

bool isBuildingType(const char* type) {
  if (!type) return false;
  const std::string t(type);
  return t == "building" || t.rfind("building.", 0) == 0 || t.rfind("building_", 0) == 0;
}

// "12", "12.5", "12 m", "12m": metres; anything else is not a height.
bool parseMetres(std::string text, double* value) {
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > 1 && text.back() == 'm') text.pop_back();
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return parseNumber(text, value);
}

double heightOf(const tinyxml2::XMLElement* poly, double default_height_m, const std::string& path,
                const std::string& id) {
  double levels = -1;
  for (const tinyxml2::XMLElement* p = poly->FirstChildElement("param"); p;
       p = p->NextSiblingElement("param")) {
    const char* key = p->Attribute("key");
    const char* value = p->Attribute("value");
    if (!key || !value) continue;
    const std::string k(key);
    double v = 0;
    if (k == "height") {
      if (!parseMetres(value, &v) || !(v > 0))
        throw fileError(path, "building '" + id + "' has height '" + value +
                                  "' (a positive number of metres expected)");
      return v;
    }
    if (k == "building:levels" && parseNumber(value, &v) && v > 0) levels = v;
  }
  return levels > 0 ? levels * kStoreyHeightM : default_height_m;
}

// Distance from p to the segment a-b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * d)).norm();
}

}  // namespace

std::vector<tracking::Building> readBuildings(const std::string& path, double default_height_m) {
  const std::string text = readPossiblyGzippedFile(path, "buildings");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw fileError(path, std::string("is not valid XML: ") + doc.ErrorStr());
  std::vector<tracking::Building> buildings;
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) return buildings;
  for (const tinyxml2::XMLElement* poly = root->FirstChildElement("poly"); poly;
       poly = poly->NextSiblingElement("poly")) {
    if (!isBuildingType(poly->Attribute("type"))) continue;
    const char* id_text = poly->Attribute("id");
    const std::string id = id_text ? id_text : "?";
    const char* shape = poly->Attribute("shape");
    tracking::Building b;
    if (!shape || !parseShape(shape, &b.footprint))
      throw fileError(path, "building '" + id + "' has no readable shape");
    // SUMO closes polygons by repeating the first point; the footprint is open.
    if (b.footprint.size() > 1 && b.footprint.front() == b.footprint.back()) b.footprint.pop_back();
    b.height_m = heightOf(poly, default_height_m, path, id);
    const std::string problem = tracking::validateBuilding(b);
    if (!problem.empty()) throw fileError(path, "building '" + id + "': " + problem);
    buildings.push_back(std::move(b));
  }
  return buildings;
}

std::string convertOsmBuildings(const std::string& osm_path, const std::string& net_path,
                                const std::string& cache_dir) {
  const auto osmError = [&](const std::string& why) {
    return std::runtime_error("OSM file '" + osm_path + "': " + why);
  };
  const std::string typemap = sumoTypemapPath("osmPolyconvert.typ.xml");
  std::string key = readPossiblyGzippedFile(osm_path, "OSM") + '\0' +
                    readPossiblyGzippedFile(net_path, "road network") + '\0' + "buildings-1";
  const std::string hash = fnv1aHex(key);
  key.clear();
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec) throw osmError("cache directory '" + cache_dir + "' cannot be created");
  const fs::path output = fs::path(cache_dir) / ("osm-" + hash + ".poly.xml");
  if (fs::is_regular_file(output, ec)) return output.string();

  common::AtomicFile polygons(output.string());
  const std::string log = (fs::path(cache_dir) / ("osm-" + hash + ".poly.log")).string();
  const std::vector<std::string> args = {
      "polyconvert",      "--osm-files", osm_path, "--net-file",
      net_path,           "--type-file", typemap,  "--all-attributes",
      "--xml-validation", "never",       "-o",     polygons.temporaryPath()};
  std::string failed;
  try {
    failed = runSumoTool(args, log);
  } catch (const std::runtime_error& e) {
    throw osmError(e.what());
  }
  if (!failed.empty() || !fs::is_regular_file(polygons.temporaryPath(), ec))
    throw osmError("polyconvert failed (" + (failed.empty() ? "no output written" : failed) +
                   "): " + lastErrorLine(log) + " (full log: " + log + ")");
  try {
    polygons.commit();
  } catch (const common::WriteError&) {
    throw osmError("converted buildings cannot be moved to '" + output.string() + "'");
  }
  return output.string();
}

std::vector<tracking::Building> generateBlocks(const RoadNetwork& network, uint64_t seed,
                                               const BlockOptions& options) {
  // Every lane's centre line, with the clearance it needs (half its width plus the margin), in
  // tracking's segment grid: a candidate tests only the segments near it, so a city of 10,000+
  // edges gets its blocks in well under a second instead of testing every pair.
  std::vector<tracking::RoadIndex::Segment> segments;
  std::vector<double> clearance;
  double widest = 0;
  for (const Edge& e : network.edges)
    for (const Lane& lane : e.lanes)
      for (size_t i = 1; i < lane.shape.size(); ++i) {
        const auto index = static_cast<std::int32_t>(segments.size());
        segments.push_back({lane.shape[i - 1], lane.shape[i], {index, 0}});
        clearance.push_back(0.5 * lane.width_m + options.clearance_m);
        widest = std::max(widest, clearance.back());
      }
  const tracking::RoadIndex index(segments, 0.0);
  std::vector<tracking::Building> blocks;
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> height(options.min_height_m, options.max_height_m);
  const double half = 0.5 * options.side_m;
  const double reach = half * std::sqrt(2.0);  // centre to corner
  const auto& box = network.boundary_m;
  for (double y = box[1] + options.pitch_m / 2; y < box[3]; y += options.pitch_m) {
    for (double x = box[0] + options.pitch_m / 2; x < box[2]; x += options.pitch_m) {
      const Eigen::Vector2d centre(x, y);
      bool clear = true;
      // A segment closer than its clearance + reach has a point in this square, so its box
      // touches one of the cells the query visits.
      index.forEachNear(centre, widest + reach, [&](const tracking::SegmentRef& ref) {
        const tracking::RoadIndex::Segment& s = segments[ref.lane];
        if (clear && segmentDistance(centre, s.a, s.b) < clearance[ref.lane] + reach) clear = false;
      });
      // The draw is made for every grid point, so one block's height does not depend on
      // whether its neighbours fit.
      const double h = height(engine);
      if (!clear) continue;
      tracking::Building b;
      b.footprint = {centre + Eigen::Vector2d(-half, -half), centre + Eigen::Vector2d(half, -half),
                     centre + Eigen::Vector2d(half, half), centre + Eigen::Vector2d(-half, half)};
      b.height_m = h;
      blocks.push_back(std::move(b));
    }
  }
  return blocks;
}

}  // namespace standoff::sumo_net
