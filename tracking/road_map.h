#pragma once
// The road network as the trackers see it: plain geometry, no SUMO. Lanes are polylines with
// cumulative arc lengths, driven in the direction of their points; a lane's successors are the
// lanes a car may continue into at its end (a junction's internal lanes are lanes too, flagged
// internal, so "approach -> internal -> exit" is two successor steps). Junctions carry a position
// and whether a traffic light controls them. A uniform grid over the segments (road_index.h)
// answers nearest-lane queries without allocating.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracking/road_index.h"

namespace standoff::tracking {

// Who has the right of way on the link from a lane into one of its successors (in order of
// strictness).
enum class LinkPriority : unsigned char {
  Major,  // the car drives on (or obeys a traffic light)
  Minor,  // the car yields: it may go only once it sees no foe (SUMO's m, =)
  Stop,   // the car stops at the line before it goes (a stop sign, an all-way stop)
};

struct RoadLane {
  std::string id;
  std::vector<Eigen::Vector2d> points;  // >= 2, in driving order, metres
  double speed_limit_mps = 13.89;
  double width_m = 3.2;
  bool internal = false;        // a junction's internal lane
  int end_junction = -1;        // index into the junctions the lane ends at, or -1
  std::vector<int> successors;  // lane indices
  // The priority of the link into each successor (same order); empty when every link is major.
  std::vector<LinkPriority> link_priority;
  // The road (a SUMO edge) the lane is one of: lanes of one road run side by side and a car
  // changes between them; -1 when unknown (the lane is a road of its own).
  int road = -1;
  // The share of the cars at the lane's end that leave by each successor (same order, summing
  // to 1), e.g. from the network's fastest routes (route_turns.h); empty when unknown, and the
  // heading-change prior of turn_prior.h decides.
  std::vector<double> turn_share;
  // The same shares for a car that came from a given road (RoadLane::road of the normal lane
  // before this lane's road); roads not listed use turn_share.
  struct TurnShareFrom {
    int from_road = -1;
    std::vector<double> share;
  };
  std::vector<TurnShareFrom> turn_share_from;

  // Filled by RoadMap: arc[i] = distance along the lane to points[i]; length_m = arc.back();
  // the lanes whose successors include this one.
  std::vector<double> arc;
  double length_m = 0;
  std::vector<int> predecessors;
};

inline LinkPriority linkPriority(const RoadLane& lane, int successor_slot) {
  return lane.link_priority.empty() ? LinkPriority::Major : lane.link_priority[successor_slot];
}

struct RoadJunction {
  Eigen::Vector2d position{0, 0};
  bool traffic_light = false;
};

struct LanePose {
  Eigen::Vector2d position{0, 0};
  Eigen::Vector2d tangent{1, 0};  // unit, in the driving direction
};

// A point's projection on a lane: arc position s, signed lateral offset (left of the driving
// direction positive) and the distance to the lane's centre line.
struct LaneMatch {
  int lane = -1;
  double s = 0;
  double lateral = 0;
  double distance = 0;
};

// The road (RoadLane::road) a car came from once it has left `leaving` by its end, when it came
// from from_road before: a junction's internal lane changes nothing, a normal lane is the road.
inline int fromRoadAfter(const RoadLane& leaving, int from_road) {
  return leaving.internal ? from_road : leaving.road;
}

class RoadMap;

// Where a successor leads through a junction: along internal lanes with one successor each to
// the first normal lane (exit; -1 when the path branches again or ends inside the junction),
// the last lane reached (the exit, or where the path branched or ended) and the time spent on
// the internal lanes at their speed limits.
struct JunctionPath {
  int exit = -1;
  int last = -1;
  double internal_s = 0;
};
JunctionPath junctionPath(const RoadMap& map, int next);

class RoadMap {
 public:
  // Validates every lane (>= 2 finite points, positive length, speed limit and width, successor
  // and junction indices in range, link priorities and turn shares one per successor; repeated
  // consecutive points are dropped) and throws
  // std::invalid_argument naming the first bad lane. cell_size_m <= 0 picks the index's cell.
  RoadMap(std::vector<RoadLane> lanes, std::vector<RoadJunction> junctions, double cell_size_m = 0);

  int laneCount() const { return static_cast<int>(lanes_.size()); }
  const RoadLane& lane(int index) const { return lanes_[index]; }
  const std::vector<RoadLane>& lanes() const { return lanes_; }
  const std::vector<RoadJunction>& junctions() const { return junctions_; }
  // Gives a lane its turn shares (RoadLane::turn_share, turn_share_from), checked as the
  // constructor checks them (std::invalid_argument naming the lane); for setting up a map before
  // it is shared, without copying it.
  void setTurnShares(int lane, std::vector<double> share,
                     std::vector<RoadLane::TurnShareFrom> share_from);
  // Index of the lane with this id, or -1 (linear: for set-up and tests, not the hot path).
  int findLane(const std::string& id) const;

  // Position and unit tangent at arc position s; beyond either end the lane is extended
  // straight along its end segment, so a prediction overshooting a dead end stays continuous.
  LanePose pointAt(int lane, double s) const;
  // Projection of p onto one lane (its nearest point).
  LaneMatch project(int lane, const Eigen::Vector2d& p) const;

  // The nearest lane within radius (lane = -1 when there is none).
  LaneMatch nearest(const Eigen::Vector2d& p, double radius) const;
  // Up to max lanes within radius, each at its nearest point, sorted by distance; returns how
  // many were written to out. Allocates nothing.
  int candidates(const Eigen::Vector2d& p, double radius, LaneMatch* out, int max) const;

  const RoadIndex& index() const { return index_; }

 private:
  LaneMatch projectOnSegment(int lane, int segment, const Eigen::Vector2d& p) const;

  std::vector<RoadLane> lanes_;
  std::vector<RoadJunction> junctions_;
  RoadIndex index_;
};

}  // namespace standoff::tracking
