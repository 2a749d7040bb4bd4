#pragma once
// Turn shares from the network's fastest routes: which way cars leave a lane's end when they
// drive the fastest route between two random roads (as standoff's random targets do, and as
// drivers roughly do; Krumm, "Where will they turn: predicting turn proportions at
// intersections", Pers. Ubiquit. Comput. 2010, predicts turns from the road network the same
// way). For every origin road the fastest routes to every other road are counted through each
// road-to-road link, equal-time routes sharing their count (Brandes' edge betweenness,
// J. Math. Sociol. 2001); a big network counts from an even sample of origins.
//
// A lane's share of successor k is then
//   w c route_k + (1 - w c) heading_k,   c = F / (F + pseudo_flow),
// where route_k is the routes' share of the road k leads to (split among the lane's successors
// that lead there), heading_k the heading-change prior (turn_prior.h), F the routes per origin
// that leave the lane's road by the lane's successors (a road few routes use keeps its heading
// prior), and w the weight of the routes. The heading part keeps every branch alive: a car
// whose own route ends (and a new one starts) may take any of them. With by_previous_road the
// lane also gets the shares of the routes that came from each road p into its road,
//   w c_p route_k|p + (1 - w c_p) share_k,
// backing off to the lane's share above where few routes came that way (as an n-gram model
// backs off to a shorter context). Measured: backing off to the heading prior instead made the
// 8 s prediction worse on three of five networks; this way it is better on all five.
#include <vector>

#include "tracking/road_map.h"
#include "tracking/turn_prior.h"

namespace standoff::tracking {

struct RouteTurnOptions {
  double route_weight = 0.8;  // w, in [0, 1]; 0 leaves the heading prior alone
  double pseudo_flow = 1.0;   // routes per origin at which a road's count is trusted half
  double heading_sigma_rad = kDefaultTurnSigmaRad;
  // Origins are all roads when roads^2 stays below this many road visits, else an even sample
  // of budget / roads of them (at least kMinOrigins): ~0.5 s on a 14,000-road city.
  double work_budget = 3e6;
  // Also the shares for a car that came from each road into the lane's road
  // (RoadLane::turn_share_from): a fastest route rarely turns back towards where it came from,
  // and a car that just turned is on its way somewhere else than one that drove straight on.
  bool by_previous_road = true;

  // Empty when valid, otherwise a message naming the offending field.
  std::string validate() const;
};

inline constexpr int kMinRouteOrigins = 64;

// The fastest routes' flow per origin from the road of each lane's end through each of the
// lane's successors: lane[i][k] for successor k (empty for internal lanes, whose successors
// continue one path; a successor path that reaches no normal lane has flow 0), and the same
// counted only over the routes that came from each road into lane i's road (lane_from[i], for
// the roads some route came from, with by_previous_road only; a lane that is a road of its own,
// RoadLane::road -1, is not listed as one).
struct RouteFlows {
  std::vector<std::vector<double>> lane;
  struct From {
    int road;
    std::vector<double> flow;
  };
  std::vector<std::vector<From>> lane_from;
};
RouteFlows routeFlows(const RoadMap& map, const RouteTurnOptions& options);

// Gives map's normal lanes turn shares (RoadLane::turn_share, and with by_previous_road
// RoadLane::turn_share_from) blending the routes' shares with the heading prior as above; with
// route_weight 0 the lanes stay as they are. In place: the map is set up once, before it is
// shared, and a copy would build its lane index again. Throws std::invalid_argument on invalid
// options.
void addRouteTurnShares(RoadMap& map, const RouteTurnOptions& options);

}  // namespace standoff::tracking
