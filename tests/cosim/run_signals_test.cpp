// runSignals: SUMO's reported lights on the road map's lanes: a link lands on the junction's
// internal lane (or on the exit lane without internal lanes), unknown lanes and malformed lights
// are skipped, and the scenario can turn the lights off.
#include "cosim/run_signals.h"

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

tracking::RoadLane lane(const std::string& id, Eigen::Vector2d a, Eigen::Vector2d b,
                        std::vector<int> successors, bool internal = false) {
  tracking::RoadLane l;
  l.id = id;
  l.points = {a, b};
  l.internal = internal;
  l.successors = std::move(successors);
  return l;
}

// in_0 -> :J_0_0 -> out_0, and in_0 -> side_0 directly (a network without internal lanes there).
std::shared_ptr<const tracking::RoadMap> junction() {
  std::vector<tracking::RoadLane> lanes{
      lane("in_0", {-100, 0}, {0, 0}, {1, 3}), lane(":J_0_0", {0, 0}, {10, 0}, {2}, true),
      lane("out_0", {10, 0}, {200, 0}, {}), lane("side_0", {0, 0}, {0, 100}, {})};
  return std::make_shared<const tracking::RoadMap>(std::move(lanes),
                                                   std::vector<tracking::RoadJunction>{});
}

SignalFacts light(std::vector<SignalFacts::Link> links, double remaining_s = 5) {
  SignalFacts f;
  f.id = "J";
  f.phases = {{20, "rG"}, {20, "Gr"}};
  f.phase = 0;
  f.remaining_s = remaining_s;
  f.links = std::move(links);
  return f;
}

TEST(RunSignals, LinksLandOnTheInternalLaneOrElseTheExit) {
  Scenario s;
  const auto map = junction();
  const auto signals =
      runSignals(s, map.get(),
                 {light({{0, "in_0", ":J_0_0", "out_0"},
                         {1, "in_0", "", "side_0"},
                         {1, "walk_0", ":J_c0_0", "walk_1"}})});  // a footpath the map lacks
  ASSERT_NE(signals, nullptr);
  EXPECT_EQ(signals->programCount(), 1);
  EXPECT_EQ(signals->state(0, 1, 0).aspect, tracking::SignalAspect::Stop);
  EXPECT_EQ(signals->state(0, 3, 0).aspect, tracking::SignalAspect::Go);
  EXPECT_EQ(signals->state(0, 1, 6).aspect, tracking::SignalAspect::Go);  // switched at 5 s
}

TEST(RunSignals, NullWhenOffWithoutAMapOrWithoutAControlledLink) {
  Scenario s;
  const auto map = junction();
  const std::vector<SignalFacts> lights{light({{0, "in_0", ":J_0_0", "out_0"}})};
  EXPECT_NE(runSignals(s, map.get(), lights), nullptr);
  EXPECT_EQ(runSignals(s, nullptr, lights), nullptr);
  EXPECT_EQ(runSignals(s, map.get(), {light({{0, "x_0", "", "y_0"}})}), nullptr);
  // A malformed program (its remaining time beyond its phase) is skipped, not fatal.
  EXPECT_EQ(runSignals(s, map.get(), {light({{0, "in_0", ":J_0_0", "out_0"}}, 99)}), nullptr);
  s.tracker.signals = false;
  EXPECT_EQ(runSignals(s, map.get(), lights), nullptr);
}

}  // namespace
}  // namespace standoff::cosim
