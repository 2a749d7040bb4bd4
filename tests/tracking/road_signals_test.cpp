// Fixed-time signal programs: the phase shown at a chase time, the next green, and the checks
// of what a program may be; on the synthetic junction (approach "in" into ":j_s", ":j_l", ":j_r").
#include "tracking/road_signals.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tracking/road_scenarios.h"

namespace standoff::tracking {
namespace {

// Link 0 (straight on): green 30 s, yellow 3 s, red 27 s; link 1 (left) red while 0 is green.
SignalProgram crossing(int phase_at_start, double remaining_s) {
  SignalProgram p;
  p.id = "j";
  p.phases = {{30, "Gr"}, {3, "yr"}, {27, "rG"}};
  p.phase_at_start = phase_at_start;
  p.remaining_at_start_s = remaining_s;
  return p;
}

struct Junction {
  std::shared_ptr<const RoadMap> map = test::junctionMap();
  int in = map->findLane("in"), straight = map->findLane(":j_s"), left = map->findLane(":j_l"),
      right = map->findLane(":j_r");
  RoadSignals signals{map->laneCount()};

  explicit Junction(SignalProgram program) {
    const int p = signals.addProgram(std::move(program));
    signals.control(*map, in, straight, p, 0);
    signals.control(*map, in, left, p, 1);
  }
};

TEST(RoadSignals, ThePhaseFollowsTheProgramFromItsStateAtTimeZero) {
  // 10 s into the green at t = 0 (20 s of it left).
  Junction j(crossing(0, 20));
  EXPECT_EQ(j.signals.state(j.in, j.straight, 0).aspect, SignalAspect::Go);
  EXPECT_NEAR(j.signals.state(j.in, j.straight, 0).since_s, 10, 1e-12);
  EXPECT_EQ(j.signals.state(j.in, j.straight, 19.9).aspect, SignalAspect::Go);
  EXPECT_EQ(j.signals.state(j.in, j.straight, 20.5).aspect, SignalAspect::Yellow);
  EXPECT_NEAR(j.signals.state(j.in, j.straight, 20.5).since_s, 0.5, 1e-12);
  EXPECT_EQ(j.signals.state(j.in, j.straight, 23.5).aspect, SignalAspect::Stop);
  EXPECT_EQ(j.signals.state(j.in, j.left, 23.5).aspect, SignalAspect::Go);
  // One cycle (60 s) later the same as at 20.5 and at 0.
  EXPECT_EQ(j.signals.state(j.in, j.straight, 80.5).aspect, SignalAspect::Yellow);
  EXPECT_NEAR(j.signals.state(j.in, j.straight, 600).since_s, 10, 1e-9);
}

TEST(RoadSignals, NextGreenIsTheStartOfTheNextPhaseThatShowsIt) {
  Junction j(crossing(0, 20));
  EXPECT_DOUBLE_EQ(j.signals.nextGo(j.in, j.straight, 5), 5);  // green now
  // Yellow from 20 to 23, red to 50, green again from 50.
  EXPECT_NEAR(j.signals.nextGo(j.in, j.straight, 21), 50, 1e-9);
  EXPECT_NEAR(j.signals.nextGo(j.in, j.straight, 49.9), 50, 1e-9);
  EXPECT_NEAR(j.signals.nextGo(j.in, j.left, 1), 23, 1e-9);
  EXPECT_NEAR(j.signals.nextGo(j.in, j.left, 70), 83, 1e-9);
}

TEST(RoadSignals, ALinkWithoutAProgramIsUnknownAndNeverWaits) {
  Junction j(crossing(2, 1));
  EXPECT_EQ(j.signals.state(j.in, j.right, 0).aspect, SignalAspect::Unknown);
  EXPECT_DOUBLE_EQ(j.signals.nextGo(j.in, j.right, 7), 7);
  EXPECT_TRUE(j.signals.controlsLaneEnd(j.in));
  EXPECT_FALSE(j.signals.controlsLaneEnd(j.map->findLane("east")));
}

TEST(RoadSignals, ALinkThatNeverOpensNeverGoes) {
  Junction j(crossing(0, 5));
  SignalProgram always_red;
  always_red.id = "closed";
  always_red.phases = {{10, "r"}, {5, "u"}};
  always_red.remaining_at_start_s = 10;
  const int p = j.signals.addProgram(always_red);
  j.signals.control(*j.map, j.in, j.right, p, 0);
  EXPECT_TRUE(std::isinf(j.signals.nextGo(j.in, j.right, 3)));
}

TEST(RoadSignals, MalformedProgramsAndLinksAreRefusedByName) {
  RoadSignals signals(8);
  SignalProgram empty;
  empty.id = "J7";
  EXPECT_THROW(
      {
        try {
          signals.addProgram(empty);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("J7"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  SignalProgram zero = crossing(0, 10);
  zero.phases[1].duration_s = 0;
  EXPECT_THROW(signals.addProgram(zero), std::invalid_argument);
  EXPECT_THROW(signals.addProgram(crossing(3, 10)), std::invalid_argument);
  EXPECT_THROW(signals.addProgram(crossing(0, 31)), std::invalid_argument);
  EXPECT_THROW(signals.addProgram(crossing(0, 0)), std::invalid_argument);

  auto map = test::junctionMap();
  const int p = signals.addProgram(crossing(0, 10));
  // "east" does not follow "in".
  EXPECT_THROW(signals.control(*map, map->findLane("in"), map->findLane("east"), p, 0),
               std::invalid_argument);
  EXPECT_THROW(signals.control(*map, map->findLane("in"), map->findLane(":j_s"), p + 1, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace standoff::tracking
