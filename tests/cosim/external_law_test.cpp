// A law from outside the registry (the Python API's seam, cosim/callback_law.h): it sees what a
// built-in law sees and flies under the same rules.
#include "cosim/callback_law.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "cosim/closed_loop.h"
#include "cosim/law_registry.h"
#include "cosim/placement.h"
#include "cosim/team.h"

namespace standoff::cosim {
namespace {

using test::carAt;
using test::ScriptedCar;

TEST(ExternalLaw, NamesMustBeShortIdentifiersOtherThanTheBuiltInLaws) {
  EXPECT_EQ(externalLawNameProblem("my_law2"), "");
  EXPECT_EQ(externalLawNameProblem("_x"), "");
  EXPECT_EQ(externalLawNameProblem(std::string(32, 'a')), "");
  EXPECT_NE(externalLawNameProblem(""), "");
  EXPECT_NE(externalLawNameProblem(std::string(33, 'a')), "");
  for (const char* bad : {"2fast", "two words", "a-b", "a,b", "é", "nmpc", "lvfg"})
    EXPECT_NE(externalLawNameProblem(bad), "") << bad;
  EXPECT_NE(externalLawNameProblem("nmpc").find("built-in"), std::string::npos);
}

TEST(CallbackLaw, ItsPlanIsTheNominalOrbitThenTheLastCommandHeld) {
  Scenario s;
  const std::vector<guidance::UavState> placement = initialPlacement(carAt(0), s, 3);
  AgentConfig config = agentConfig(s, Law::External, 0, nullptr, nullptr);
  CallbackLaw law(config, [](const LawInput&) { return guidance::Control(45, -0.05); });
  ASSERT_EQ(law.plan().cols(), s.nmpc.horizon);
  EXPECT_DOUBLE_EQ(law.plan()(0, 0), s.uav.v0);
  EXPECT_DOUBLE_EQ(law.plan()(1, s.nmpc.horizon - 1), s.uav.v0 / s.standoff.rd);
  EXPECT_THROW(CallbackLaw(config, {}), std::invalid_argument);
}

// Records every UAV's state and command of every team at every step.
class FlightRecorder : public ChaseObserver {
 public:
  void onStep(const ChaseStep& step) override {
    if (flights.empty()) flights.resize(step.laws.size());
    for (size_t l = 0; l < step.laws.size(); ++l)
      for (const UavSample& u : step.laws[l].samples)
        flights[l].push_back({u.position.x(), u.position.y(), u.flown.x(), u.flown.y(),
                              u.fused_estimate.x(), u.fused_estimate.y()});
  }
  std::vector<std::vector<std::vector<double>>> flights;  // [team][sample][value]
};

// An external law that hands every decision to the built-in LVFG flies exactly as the built-in
// LVFG: same placement, radar noise, fused track, link and limits; nothing is lost at the seam.
TEST(ExternalLaw, ForwardingToTheBuiltInLvfgFliesExactlyAsTheBuiltInLvfg) {
  Scenario s;
  s.control.warmup_s = 20;
  const uint64_t seed = 7;
  const std::vector<guidance::UavState> placement = initialPlacement(carAt(0), s, seed);
  int calls = 0;
  const ExternalLaw forwarding{"forwarding", [&calls](const AgentConfig& config) {
                                 AgentConfig builtin = config;
                                 builtin.law = Law::Lvfg;
                                 std::shared_ptr<GuidanceLaw> lvfg = makeGuidanceLaw(builtin);
                                 return std::make_unique<CallbackLaw>(
                                     config, [lvfg, &calls](const LawInput& in) {
                                       ++calls;
                                       return lvfg->decide(in).command;
                                     });
                               }};
  ScriptedCar car(s.control.Ts);
  car.start();
  std::vector<Team> teams;
  teams.emplace_back(s, Law::Lvfg, placement, seed);
  teams.emplace_back(s, forwarding, placement, seed);
  EXPECT_EQ(teams[1].name(), "forwarding");
  EXPECT_EQ(teams[1].law(), Law::External);
  FlightRecorder recorder;
  runChaseLoop(car, teams, ChaseLoopOptions{s.control.Ts, 200, {}}, {&recorder});
  ASSERT_EQ(recorder.flights.size(), 2u);
  ASSERT_FALSE(recorder.flights[0].empty());
  EXPECT_EQ(recorder.flights[0], recorder.flights[1]);
  EXPECT_GT(calls, 2 * 390);  // it decided (nearly) every step, not the nominal orbit
}

// The stepped loop (perceive, then finishStep) is the loop runChaseLoop runs.
TEST(ChaseLoop, SteppingItByHandEqualsRunningIt) {
  Scenario s;
  const std::vector<guidance::UavState> placement = initialPlacement(carAt(0), s, 5);
  const auto fly = [&](bool by_hand) {
    ScriptedCar car(s.control.Ts);
    car.start();
    std::vector<Team> teams;
    teams.emplace_back(s, Law::Nmpc, placement, 5);
    FlightRecorder recorder;
    const ChaseLoopOptions options{s.control.Ts, 30, {}};
    if (by_hand) {
      ChaseLoop loop(car, teams, options, {&recorder});
      int steps = 0;
      do {
        loop.perceive();
        ++steps;
      } while (loop.finishStep());
      EXPECT_EQ(steps, 61);  // t = 0, 0.5, ..., 30 s
      EXPECT_EQ(loop.step(), 60);
      EXPECT_EQ(loop.result().end_reason, "duration");
    } else {
      runChaseLoop(car, teams, options, {&recorder});
    }
    return recorder.flights;
  };
  EXPECT_EQ(fly(true), fly(false));
}

}  // namespace
}  // namespace standoff::cosim
