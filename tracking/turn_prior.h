#pragma once
// Which way a car leaves the end of a lane, before any return says so: drivers go straight on
// more often than they turn, and turn back least. A successor's prior weight is
// exp(-turn^2 / (2 sigma^2)) of the heading change of the manoeuvre it starts (sigma = 1.4 rad
// makes a right-angle turn 0.53 of straight on, a U-turn 0.08), normalised over the lane's
// successors.
//
// The manoeuvre is measured from the end of the lane to the start of the first normal lane the
// successor leads to: SUMO cuts a junction's path into several internal lanes (a left turn or
// a U-turn often starts with a short straight piece), so the successor's own end would call a
// U-turn a right angle and a left turn straight on.
#include "tracking/road_map.h"

namespace standoff::tracking {

// The prior's width: 1.4 rad measured a little better than 1 (and clearly better than 0.7) for
// the 8 s prediction on four of five network shapes; a narrower prior also starves the
// hypothesis of a real U-turn. The one default of RoadTrackerOptions, RoadPredictionOptions and
// RoadHypotheses::splitAtLaneEnds.
inline constexpr double kDefaultTurnSigmaRad = 1.4;
// The successors of one lane that the prior, the split and the prediction consider (SUMO's
// lanes have a handful; the rest of a lane with more would get no share).
inline constexpr int kMaxTurnSuccessors = 8;

// Heading change [rad, (-pi, pi]] from the end of `from` to the start of the normal lane that
// its successor `next` leads to (through internal lanes with one successor each; where the path
// branches again or ends, the end of the last lane reached).
double turnAngle(const RoadMap& map, int from, int next);

// Of the first min(max, successors) successors of `lane`, the one the least heading change
// leads to (the heading prior's heaviest, whatever its width); -1 at a dead end.
int straightestSuccessor(const RoadMap& map, int lane, int max);

// Writes the first min(max, successors) successors of `lane` and their prior probabilities
// (summing to 1): the lane's turn shares when the map has them (RoadLane::turn_share, e.g. from
// the fastest routes of route_turns.h), otherwise the heading-change prior below. Returns the
// count (0 at a dead end). Allocates nothing.
// from_road (RoadHypothesis::from_road; -1 unknown) picks the lane's shares for a car that came
// from that road (RoadLane::turn_share_from) when the map has them.
int turnPrior(const RoadMap& map, int lane, double turn_sigma_rad, int max, int* next,
              double* weight, int from_road = -1);

// The heading-change prior alone, whatever shares the map has.
int headingTurnPrior(const RoadMap& map, int lane, double turn_sigma_rad, int max, int* next,
                     double* weight);

}  // namespace standoff::tracking
