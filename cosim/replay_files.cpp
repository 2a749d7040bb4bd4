#include "cosim/replay_files.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/atomic_file.h"
#include "sumo_net/xml_text.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.15g", v);  // 0.1, not 0.10000000000000001
  return text;
}

std::string joined(const fs::path& sumo_dir, const std::vector<std::string>& files) {
  std::string out;
  for (const auto& f : files)
    out += (out.empty() ? "" : ",") + sumo_net::xmlEscaped(replayPath(sumo_dir, f));
  return out;
}

bool inside(const fs::path& file, const fs::path& folder) {
  const auto rel = file.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::string replayPath(const fs::path& sumo_dir, const std::string& file) {
  const fs::path dir = fs::absolute(sumo_dir).lexically_normal();
  const fs::path abs = fs::absolute(file).lexically_normal();
  if (inside(abs, dir.parent_path())) return abs.lexically_relative(dir).string();
  return abs.string();
}

void writeReplayConfig(const fs::path& sumo_dir, const ReplaySpec& spec) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- written by standoff: `sumo -c run.sumocfg` replays this run's traffic; files of the "
       "run folder are named relative to this folder, others absolute -->\n"
    << "<configuration>\n  <input>\n    <net-file value=\""
    << sumo_net::xmlEscaped(replayPath(sumo_dir, spec.net)) << "\"/>\n";
  // SUMO loads additional files before routes, so vTypes defined there are known to the routes.
  if (!spec.additionals.empty())
    x << "    <additional-files value=\"" << joined(sumo_dir, spec.additionals) << "\"/>\n";
  if (!spec.routes.empty())
    x << "    <route-files value=\"" << joined(sumo_dir, spec.routes) << "\"/>\n";
  x << "  </input>\n  <time>\n    <begin value=\"" << number(spec.begin_s)
    << "\"/>\n    <end value=\"" << number(spec.end_s) << "\"/>\n    <step-length value=\""
    << number(spec.step_s) << "\"/>\n  </time>\n"
    << "  <processing>\n    <time-to-teleport value=\"" << static_cast<int>(spec.time_to_teleport_s)
    << "\"/>\n    <ignore-route-errors value=\"true\"/>\n  </processing>\n"
    << "  <random_number>\n    <seed value=\"" << (spec.seed % 2147483647)
    << "\"/>\n  </random_number>\n"
    << "  <report>\n    <no-step-log value=\"true\"/>\n    <no-warnings value=\"true\"/>\n  "
       "</report>\n"
    << "</configuration>\n";
  common::writeFileAtomically((sumo_dir / "run.sumocfg").string(), x.str());
}

void writeTargetRoute(const fs::path& path, const TrafficSource& source) {
  std::string edges;
  const std::vector<std::string> route =
      source.targetRoute().empty() ? source.drivenEdges() : source.targetRoute();
  for (const auto& e : route) edges += (edges.empty() ? "" : " ") + sumo_net::xmlEscaped(e);
  char depart[40];
  // SUMO keeps times in milliseconds.
  std::snprintf(depart, sizeof depart, "%.3f", source.targetInsertionTime());
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n"
    << "  <!-- the target: its whole route (driven, then ahead), inserted as standoff inserted it "
       "-->\n"
    << "  <vType id=\"" << kTargetVehicleType << "\" speedDev=\"0\"/>\n"
    << "  <vehicle id=\"" << sumo_net::xmlEscaped(source.targetId()) << "\" type=\""
    << kTargetVehicleType << "\" depart=\"" << depart
    << "\" departLane=\"best\" departPos=\"base\" departSpeed=\"max\"";
  if (std::isfinite(source.targetSpeedFactor()))
    x << " speedFactor=\"" << number(source.targetSpeedFactor()) << "\"";
  x << ">\n    <route edges=\"" << edges << "\"/>\n  </vehicle>\n</routes>\n";
  common::writeFileAtomically(path.string(), x.str());
}

}  // namespace standoff::cosim
