#pragma once
// Small road networks and chase recordings built in code, for the render tests and benchmark.
#include <cmath>
#include <string>
#include <vector>

#include "record/timeseries.h"
#include "sumo_net/road_network.h"

namespace standoff::render::test {

// A grid of two-lane streets (spacing_m apart) with one fast avenue through the middle.
inline sumo_net::RoadNetwork gridNetwork(int blocks = 8, double spacing_m = 250) {
  sumo_net::RoadNetwork net;
  net.path = "<synthetic grid>";
  const double size = blocks * spacing_m;
  net.boundary_m = {0, 0, size, size};
  auto addEdge = [&](const std::string& id, Eigen::Vector2d a, Eigen::Vector2d b, double speed) {
    sumo_net::Edge edge;
    edge.id = id;
    edge.speed_mps = speed;
    edge.passenger_allowed = true;
    const Eigen::Vector2d dir = (b - a).normalized();
    const Eigen::Vector2d left(-dir.y(), dir.x());
    for (int lane = 0; lane < 2; ++lane) {
      sumo_net::Lane l;
      l.id = id + "_" + std::to_string(lane);
      l.speed_mps = speed;
      const double offset = -1.6 - 3.2 * lane;  // right-hand traffic
      l.shape = {a + left * offset, b + left * offset};
      edge.lanes.push_back(l);
    }
    net.edges.push_back(edge);
  };
  for (int i = 0; i <= blocks; ++i) {
    const double c = i * spacing_m;
    const double speed = (i == blocks / 2) ? 27.8 : (i % 4 == 0 ? 19.4 : 13.9);
    addEdge("h" + std::to_string(i) + "f", {0, c}, {size, c}, speed);
    addEdge("h" + std::to_string(i) + "b", {size, c}, {0, c}, speed);
    addEdge("v" + std::to_string(i) + "f", {c, 0}, {c, size}, 13.9);
    addEdge("v" + std::to_string(i) + "b", {c, size}, {c, 0}, 13.9);
    for (int j = 0; j <= blocks; ++j) {
      sumo_net::Junction junction;
      junction.id = "j" + std::to_string(i) + "_" + std::to_string(j);
      junction.position = {c, j * spacing_m};
      const double h = 6.6;
      junction.shape = {{c - h, j * spacing_m - h},
                        {c + h, j * spacing_m - h},
                        {c + h, j * spacing_m + h},
                        {c - h, j * spacing_m + h}};
      net.junctions.push_back(junction);
    }
  }
  return net;
}

// A target driving east along the avenue and two UAVs circling it at r_d with opposite phase.
inline std::vector<record::TimeseriesRow> circlingRecording(const std::vector<std::string>& laws,
                                                            double duration_s, double rd_m = 500,
                                                            int uavs = 2) {
  std::vector<record::TimeseriesRow> rows;
  const double ts = 0.5, speed = 12, y = 1000;
  for (const auto& law : laws) {
    const double phase_offset = law == "lvfg" ? 0.4 : 0.0;
    for (int k = 0; ts * k <= duration_s + 1e-9; ++k) {
      const double t = ts * k;
      const double tx = 300 + speed * t;
      for (int u = 0; u < uavs; ++u) {
        record::TimeseriesRow r;
        r.guidance = law;
        r.t = t;
        r.uav = u;
        const double theta = 0.06 * t + 2 * M_PI * u / uavs + phase_offset * u;
        const double radius = rd_m + 40 * std::cos(0.05 * t + u);
        r.x = tx + radius * std::cos(theta);
        r.y = y + radius * std::sin(theta);
        r.psi = theta + M_PI / 2;
        r.v = 30;
        r.u_v = 30;
        r.omega = 0.06;
        r.u_omega = 0.06;
        r.target_x = tx;
        r.target_y = y;
        r.target_vx = speed;
        r.target_vy = 0;
        r.est_x = tx + 8 * std::sin(0.3 * t);
        r.est_y = y + 6 * std::cos(0.2 * t);
        r.est_vx = speed + 0.3 * std::sin(t);
        r.est_vy = 0.2 * std::cos(t);
        r.measured = (k % 2 == 0);
        r.range_m = r.measured ? std::hypot(r.x - tx, r.y - y) : std::nan("");
        r.standoff_error_m = std::abs(std::hypot(r.x - tx, r.y - y) - rd_m);
        r.phase_deg = 180 - phase_offset * 180 / M_PI;
        r.solve_us = 900;
        r.iterations = law == "nmpc" ? 12 : 0;
        r.est_pxx = 150;
        r.est_pxy = 40;
        r.est_pyy = 60;
        r.target_heading = 0;
        r.lost = false;
        rows.push_back(r);
      }
    }
  }
  return rows;
}

}  // namespace standoff::render::test
