#include "cosim/replay_files.h"

#include <sstream>

#include "cosim/atomic_file.h"
#include "sumo_net/xml_text.h"

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

}  // namespace

void writeReplayConfig(const fs::path& sumo_dir, const std::string& net,
                       const std::vector<std::string>& routes, const Scenario& s, uint64_t seed,
                       double end_time) {
  std::string joined;
  for (const auto& f : routes) joined += (joined.empty() ? "" : ",") + sumo_net::xmlEscaped(f);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- written by standoff: `sumo -c run.sumocfg` replays this run's traffic -->\n"
    << "<configuration>\n  <input>\n    <net-file value=\"" << sumo_net::xmlEscaped(absolute(net))
    << "\"/>\n";
  if (!joined.empty()) x << "    <route-files value=\"" << joined << "\"/>\n";
  x << "  </input>\n  <time>\n    <begin value=\"0\"/>\n    <end value=\"" << end_time
    << "\"/>\n    <step-length value=\"" << s.sumo_step_s << "\"/>\n  </time>\n"
    << "  <processing>\n    <time-to-teleport value=\"" << static_cast<int>(s.time_to_teleport_s)
    << "\"/>\n    <ignore-route-errors value=\"true\"/>\n  </processing>\n"
    << "  <random_number>\n    <seed value=\"" << (seed % 2147483647)
    << "\"/>\n  </random_number>\n"
    << "  <report>\n    <no-step-log value=\"true\"/>\n    <no-warnings value=\"true\"/>\n  "
       "</report>\n"
    << "</configuration>\n";
  writeFileAtomically((sumo_dir / "run.sumocfg").string(), x.str());
}

void writeTargetRoute(const fs::path& path, const TrafficSource& source) {
  std::string edges;
  for (const auto& e : source.drivenEdges())
    edges += (edges.empty() ? "" : " ") + sumo_net::xmlEscaped(e);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n"
    << "  <!-- the edges the target drove, in order -->\n"
    << "  <vehicle id=\"" << sumo_net::xmlEscaped(source.targetId()) << "\" depart=\""
    << source.targetDepartTime()
    << "\" departLane=\"best\" departPos=\"base\" departSpeed=\"max\">\n"
    << "    <route edges=\"" << edges << "\"/>\n  </vehicle>\n</routes>\n";
  writeFileAtomically(path.string(), x.str());
}

}  // namespace standoff::cosim
