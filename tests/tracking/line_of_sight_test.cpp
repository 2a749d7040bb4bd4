// The line of sight from an aircraft to the car past buildings: exact geometry on hand-made
// cases, and the grid index against testing every building.
#include "tracking/line_of_sight.h"

#include <random>

#include <gtest/gtest.h>

namespace standoff::tracking {
namespace {

Building box(double x0, double y0, double x1, double y1, double height) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, height};
}

// The aircraft at (500, 0) and 150 m, the car at the origin and 1.5 m: the line climbs
// 148.5 / 500 = 0.297 m per metre away from the car.
const Eigen::Vector2d kUav(500, 0), kCar(0, 0);
constexpr double kUavHeight = 150, kCarHeight = 1.5;

bool blocked(const std::vector<Building>& buildings) {
  return BuildingMap(buildings).blocks(kUav, kUavHeight, kCar, kCarHeight);
}

TEST(LineOfSight, ABuildingBlocksWhenTheLinePassesBelowItsRoof) {
  // Its near wall 20 m from the car, where the line is 1.5 + 20 x 0.297 = 7.44 m high.
  EXPECT_TRUE(blocked({box(20, -10, 40, 10, 7.5)}));
  EXPECT_FALSE(blocked({box(20, -10, 40, 10, 7.4)}));
  // The same building farther out is under the line.
  EXPECT_FALSE(blocked({box(200, -10, 220, 10, 30)}));
  EXPECT_TRUE(blocked({box(200, -10, 220, 10, 61)}));  // 1.5 + 200 x 0.297 = 60.9 m
}

TEST(LineOfSight, BuildingsBesideBehindOrBeyondTheLineDoNotBlock) {
  EXPECT_FALSE(blocked({box(20, 5, 40, 25, 100)}));      // beside the line
  EXPECT_FALSE(blocked({box(-40, -10, -20, 10, 100)}));  // behind the car
  EXPECT_FALSE(blocked({box(520, -10, 540, 10, 500)}));  // beyond the aircraft
  EXPECT_FALSE(blocked({}));
}

TEST(LineOfSight, ACarInsideAFootprintIsHiddenByItsRoof) {
  EXPECT_TRUE(blocked({box(-5, -5, 5, 5, 3)}));   // a covered car park
  EXPECT_FALSE(blocked({box(-5, -5, 5, 5, 1)}));  // a low wall around the car
}

TEST(LineOfSight, ACarInTheNotchOfAUShapedBuildingIsSeenThroughTheOpening) {
  // A U open towards -y: the notch is x 20-40, y 0-30, inside the building's bounding box.
  const Building u_shape{{{0, 0}, {20, 0}, {20, 30}, {40, 30}, {40, 0}, {60, 0}, {60, 50}, {0, 50}},
                         30};
  const BuildingMap map({u_shape});
  const Eigen::Vector2d car(30, 10);
  EXPECT_FALSE(map.blocks({30, -490}, 150, car, 1.5));  // out through the opening
  EXPECT_TRUE(map.blocks({30, 510}, 150, car, 1.5));    // through the back wall, 20 m away
  EXPECT_TRUE(map.blocks({530, 10}, 150, car, 1.5));    // through the right arm
}

TEST(LineOfSight, TheGridAnswersAsTestingEveryBuildingDoes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(0, 2000), size(8, 40), height(5, 40);
  std::vector<Building> city;
  for (int i = 0; i < 800; ++i) {
    const double x = where(rng), y = where(rng);
    city.push_back(box(x, y, x + size(rng), y + size(rng), height(rng)));
  }
  const BuildingMap indexed(city, 50.0);
  const BuildingMap one_cell(city, 1e6);  // every building in one cell: tested one by one
  int blocked_looks = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d car(where(rng), where(rng));
    const double bearing = 6.283185307179586 * (where(rng) / 2000);
    const Eigen::Vector2d uav = car + 500 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const bool a = indexed.blocks(uav, 100, car, 1.5);
    ASSERT_EQ(a, one_cell.blocks(uav, 100, car, 1.5)) << "look " << i;
    blocked_looks += a;
  }
  // A dense random city at 100 m: some looks blocked, most not.
  EXPECT_GT(blocked_looks, 100);
  EXPECT_LT(blocked_looks, 1900);
}

TEST(LineOfSight, ValidationNamesWhatIsWrong) {
  EXPECT_EQ(validateBuilding(box(0, 0, 1, 1, 5)), "");
  EXPECT_NE(validateBuilding({{{0, 0}, {1, 1}}, 5}), "");
  EXPECT_NE(validateBuilding(box(0, 0, 1, 1, 0)), "");
  EXPECT_NE(validateBuilding({{{0, 0}, {1, 0}, {0, NAN}}, 5}), "");
}

}  // namespace
}  // namespace standoff::tracking
