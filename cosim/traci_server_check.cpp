#include "cosim/traci_server_check.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace standoff::cosim {
namespace fs = std::filesystem;
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string describe(const std::array<double, 4>& b, int edges) {
  return "boundary " + number(b[0]) + "," + number(b[1]) + "," + number(b[2]) + "," + number(b[3]) +
         ", " + std::to_string(edges) + " edges";
}

bool sameNetwork(const ServerFacts& server, const sumo_net::RoadNetwork& net) {
  if (server.non_internal_edges != net.nonInternalEdgeCount()) return false;
  for (int i = 0; i < 4; ++i) {
    // The server reports the boundary as parsed from the same file: equal up to print rounding.
    const double tolerance = 0.01 + 1e-6 * std::fabs(net.boundary_m[i]);
    if (std::fabs(server.boundary_m[i] - net.boundary_m[i]) > tolerance) return false;
  }
  return true;
}

bool readable(const std::string& path) {
  std::ifstream probe(path);
  return fs::is_regular_file(path) && probe.good();
}

// The server's own network file, read from here: its net-file option is absolute, or relative to
// the server's working directory, which we can only guess is ours; the comparison with what the
// server reports catches a wrong guess.
void loadServerNetwork(const ChaseRequest& r, const ServerFacts& server, ResolvedInputs& in) {
  const std::string& where = server.address;
  if (server.net_file.empty())
    throw InputError(where + ": the server does not say which network it runs; give --net");
  const std::string path = fs::absolute(server.net_file).lexically_normal().string();
  if (!readable(path))
    throw InputError(where + ": the server's network " + server.net_file +
                     " cannot be read from here; give --net with a copy of it");
  sumo_net::RoadNetwork net;
  try {
    net = sumo_net::loadRoadNetwork(path);
  } catch (const std::exception& e) {
    throw InputError(where + ": the server's network " + server.net_file +
                     " cannot be read from here (" + e.what() + "); give --net with a copy of it");
  }
  if (!sameNetwork(server, net))
    throw InputError(where + ": the server's network " + server.net_file + " (" +
                     describe(server.boundary_m, server.non_internal_edges) + ") is not " + path +
                     " (" + describe(net.boundary_m, net.nonInternalEdgeCount()) +
                     "); give --net with a copy of the server's network");
  if (r.target.empty() && net.passengerEdges().empty())
    throw InputError(where + ": the server's network " + path +
                     " has no roads open to passenger cars");
  in.net_path = path;
  in.network = std::move(net);
  resolveGeoProjection(in);
}

}  // namespace

int serverStepsPerControlStep(const ServerFacts& server, double control_ts_s) {
  if (!(server.step_s > 0) || !std::isfinite(server.step_s))
    throw InputError(server.address + ": the server reports a step length of " +
                     number(server.step_s) + " s");
  const double ratio = control_ts_s / server.step_s;
  const double whole = std::round(ratio);
  if (whole >= 1 && std::fabs(ratio - whole) <= 1e-9 * whole) return static_cast<int>(whole);
  const double fitting_ts = std::max(1.0, std::ceil(ratio)) * server.step_s;
  throw InputError(server.address + ": the server's step length " + number(server.step_s) +
                   " s does not divide control.Ts = " + number(control_ts_s) +
                   " s; use --set control.Ts=" + number(fitting_ts) +
                   " or restart the server with --step-length " + number(control_ts_s));
}

void acceptTraciServer(const ChaseRequest& r, const ServerFacts& server, ResolvedInputs& in) {
  serverStepsPerControlStep(server, r.scenario.control.Ts);
  if (!in.network) {
    loadServerNetwork(r, server, in);
  } else if (!sameNetwork(server, *in.network)) {
    throw InputError(server.address + ": the server runs network " + server.net_file + " (" +
                     describe(server.boundary_m, server.non_internal_edges) + "), not " +
                     in.net_path + " (" +
                     describe(in.network->boundary_m, in.network->nonInternalEdgeCount()) + ")");
  }
  in.server_step_s = server.step_s;
}

}  // namespace standoff::cosim
