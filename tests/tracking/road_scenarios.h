#pragma once
// Synthetic roads and drives for the road tracker's tests: small RoadMaps (a two-way straight,
// a two-way ring, a junction with straight/left/right branches, a U-turn) and a car driving a
// path of centre-line sections (on or off the map) at a speed given by a function of time and
// distance, with a lateral offset inside the lane drawn once per run.
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracking/road_map.h"

namespace standoff::tracking::test {

inline RoadLane makeLane(const std::string& id, std::vector<Eigen::Vector2d> points,
                         bool internal = false, double speed = 13.89) {
  RoadLane lane;
  lane.id = id;
  lane.points = std::move(points);
  lane.internal = internal;
  lane.speed_limit_mps = speed;
  return lane;
}

inline std::vector<Eigen::Vector2d> arcPoints(Eigen::Vector2d centre, double radius, double from,
                                              double to, int pieces) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= pieces; ++i) {
    const double phi = from + (to - from) * i / pieces;
    points.push_back(centre + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi)));
  }
  return points;
}

inline std::shared_ptr<const RoadMap> buildMap(std::vector<RoadLane> lanes,
                                               const std::vector<std::pair<int, int>>& links) {
  for (const auto& [from, to] : links) lanes[from].successors.push_back(to);
  return std::make_shared<const RoadMap>(std::move(lanes), std::vector<RoadJunction>{});
}

// A 4 km two-way road along x: "east" at y = 0 and "west" at y = 3.2.
inline std::shared_ptr<const RoadMap> straightMap() {
  return buildMap(
      {makeLane("east", {{0, 0}, {4000, 0}}), makeLane("west", {{4000, 3.2}, {0, 3.2}})}, {});
}

// A ring of radius 150 m driven counter-clockwise, and the clockwise ring 3.2 m outside it.
inline std::shared_ptr<const RoadMap> ringMap() {
  std::vector<Eigen::Vector2d> cw = arcPoints({0, 0}, 153.2, 2 * M_PI, 0.0, 144);
  return buildMap({makeLane("ccw", arcPoints({0, 0}, 150.0, 0.0, 2 * M_PI, 144)),
                   makeLane("cw", std::move(cw))},
                  {{0, 0}, {1, 1}});
}

// An approach from the west ending at (0, 0); internal lanes straight on, left (radius 12) and
// right; exits east, north and south; the approach's opposite lane back west.
inline std::shared_ptr<const RoadMap> junctionMap() {
  return buildMap({makeLane("in", {{-600, 0}, {0, 0}}),                                        // 0
                   makeLane(":j_s", {{0, 0}, {12, 0}}, true),                                  // 1
                   makeLane(":j_l", arcPoints({0, 12}, 12.0, -M_PI / 2, 0.0, 12), true, 6.5),  // 2
                   makeLane(":j_r", arcPoints({0, -12}, 12.0, M_PI / 2, 0.0, 12), true, 6.5),  // 3
                   makeLane("east", {{12, 0}, {800, 0}}),                                      // 4
                   makeLane("north", {{12, 12}, {12, 800}}),                                   // 5
                   makeLane("south", {{12, -12}, {12, -800}}),                                 // 6
                   makeLane("in_back", {{0, 3.2}, {-600, 3.2}})},                              // 7
                  {{0, 1}, {0, 2}, {0, 3}, {1, 4}, {2, 5}, {3, 6}});
}

// junctionMap() with a traffic light at (0, 0) that the approach "in" ends at.
inline std::shared_ptr<const RoadMap> junctionWithLightMap() {
  auto plain = junctionMap();
  std::vector<RoadLane> lanes = plain->lanes();
  lanes[0].end_junction = 0;
  RoadJunction light;
  light.traffic_light = true;
  return std::make_shared<const RoadMap>(std::move(lanes), std::vector<RoadJunction>{light});
}

// A 600 m road east, a U-turn of radius 3.2 at its end onto the road back west, and a straight
// continuation east.
inline std::shared_ptr<const RoadMap> uTurnMap() {
  return buildMap(
      {makeLane("out", {{0, 0}, {600, 0}}),                                           // 0
       makeLane(":u", arcPoints({600, 3.2}, 3.2, -M_PI / 2, M_PI / 2, 12), true, 4),  // 1
       makeLane("back", {{600, 6.4}, {0, 6.4}}),                                      // 2
       makeLane(":s", {{600, 0}, {612, 0}}, true),                                    // 3
       makeLane("beyond", {{612, 0}, {1400, 0}})},                                    // 4
      {{0, 1}, {1, 2}, {0, 3}, {3, 4}});
}

inline std::vector<Eigen::Vector2d> lanePoints(const RoadMap& map,
                                               const std::vector<std::string>& ids) {
  std::vector<Eigen::Vector2d> points;
  for (const std::string& id : ids)
    for (const Eigen::Vector2d& p : map.lane(map.findLane(id)).points)
      if (points.empty() || (p - points.back()).norm() > 1e-9) points.push_back(p);
  return points;
}

struct PathSection {
  std::vector<Eigen::Vector2d> points;
  bool on_road = true;
};

// A car driving a chain of sections at speed(t, d) (d: distance driven), sampled every Ts.
class PathDrive {
 public:
  PathDrive(std::vector<PathSection> sections, std::function<double(double, double)> speed)
      : speed_(std::move(speed)) {
    for (const PathSection& section : sections)
      for (const Eigen::Vector2d& p : section.points) {
        if (!points_.empty() && (p - points_.back()).norm() < 1e-9) continue;
        if (!points_.empty())
          arc_.push_back(arc_.back() + (p - points_.back()).norm());
        else
          arc_.push_back(0.0);
        points_.push_back(p);
        on_road_.push_back(section.on_road);
      }
  }

  // Positions every Ts for steps samples, with a constant lateral offset.
  void sample(double Ts, int steps, double lateral_offset) {
    truth.clear();
    on_road.clear();
    double d = 0, t = 0;
    const int substeps = 10;
    for (int k = 0; k < steps; ++k) {
      if (k > 0)
        for (int i = 0; i < substeps; ++i, t += Ts / substeps) d += speed_(t, d) * Ts / substeps;
      int seg = 0;
      while (seg + 2 < static_cast<int>(points_.size()) && arc_[seg + 1] < d) ++seg;
      const Eigen::Vector2d dir = (points_[seg + 1] - points_[seg]).normalized();
      const Eigen::Vector2d normal(-dir.y(), dir.x());
      truth.push_back(points_[seg] + dir * (d - arc_[seg]) + lateral_offset * normal);
      on_road.push_back(on_road_[seg] && on_road_[seg + 1]);
    }
  }
  double length() const { return arc_.back(); }

  std::vector<Eigen::Vector2d> truth;
  std::vector<bool> on_road;

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> arc_;
  std::vector<bool> on_road_;
  std::function<double(double, double)> speed_;
};

}  // namespace standoff::tracking::test
