#pragma once
// SUMO's textual shapes and boundaries: "x,y x,y ..." (a z after a second comma is dropped) and
// "xmin,ymin,xmax,ymax".
#include <array>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace standoff::sumo_net {

// False (and `points` unspecified) on malformed text.
bool parseShape(std::string_view text, std::vector<Eigen::Vector2d>* points);
bool parseBoundary(std::string_view text, std::array<double, 4>* boundary);
// A whole-string decimal number; false on junk or an empty string.
bool parseNumber(std::string_view text, double* value);

}  // namespace standoff::sumo_net
