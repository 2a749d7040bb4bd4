#include "sumo_net/shape_text.h"

#include <cstdlib>
#include <string>

namespace standoff::sumo_net {
namespace {

// Splits on `separator`, skipping empty pieces produced by repeated separators or padding.
template <typename Visit>
bool forEachPiece(std::string_view text, char separator, Visit visit) {
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find(separator, pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view piece = text.substr(pos, end - pos);
    if (!piece.empty() && !visit(piece)) return false;
    pos = end + 1;
  }
  return true;
}

}  // namespace

bool parseNumber(std::string_view text, double* value) {
  const std::string copy(text);  // strtod needs a terminated string
  if (copy.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size();
}

bool parseShape(std::string_view text, std::vector<Eigen::Vector2d>* points) {
  points->clear();
  return forEachPiece(text, ' ', [&](std::string_view point) {
    double coords[3];
    int count = 0;
    const bool ok = forEachPiece(point, ',', [&](std::string_view number) {
      if (count == 3) return false;
      return parseNumber(number, &coords[count++]);
    });
    if (!ok || count < 2) return false;
    points->emplace_back(coords[0], coords[1]);
    return true;
  });
}

bool parseBoundary(std::string_view text, std::array<double, 4>* boundary) {
  int count = 0;
  const bool ok = forEachPiece(text, ',', [&](std::string_view number) {
    if (count == 4) return false;
    return parseNumber(number, &(*boundary)[count++]);
  });
  return ok && count == 4;
}

}  // namespace standoff::sumo_net
