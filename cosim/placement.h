#pragma once
// Initial placement of the team around the target's first position: each UAV outside the
// standoff circle, at random phases at least a minimum gap apart, numbered counter-clockwise
// (the slot order), with a random heading and the nominal speed. Both guidance laws start from
// the same placement.
#include <cstdint>
#include <vector>

#include "cosim/scenario.h"
#include "guidance/uav_model.h"

namespace standoff::cosim {

std::vector<guidance::UavState> initialPlacement(const Eigen::Vector2d& target, const Scenario& s,
                                                 uint64_t seed);

}  // namespace standoff::cosim
