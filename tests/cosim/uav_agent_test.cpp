// What an agent decides carries its law's solver verdict.
#include "cosim/uav_agent.h"

#include <gtest/gtest.h>

#include "cosim/placement.h"
#include "cosim/team.h"

namespace standoff::cosim {
namespace {

// Decisions of the first `steps` control steps that had an estimate, for a fixed target.
std::vector<AgentDecision> decisions(const Scenario& s, Law law, int steps) {
  const Eigen::Vector2d target(0, 0);
  Team team(s, law, initialPlacement(target, s, 4), 9);
  std::vector<AgentDecision> out;
  for (int step = 0; step < steps; ++step) {
    for (const AgentDecision& d : team.decide(step, target))
      if (d.has_estimate) out.push_back(d);
    team.fly();
  }
  return out;
}

TEST(UavAgent, AnNmpcSolveCutShortIsReportedAsNotConverged) {
  Scenario s;
  s.nmpc.max_iterations = 1;  // far too few for a solve from the nominal orbit to converge
  s.nmpc.orbit_restart = false;
  const std::vector<AgentDecision> d = decisions(s, Law::Nmpc, 6);
  ASSERT_FALSE(d.empty());
  int unconverged = 0;
  for (const AgentDecision& a : d) {
    unconverged += !a.converged();
    if (!a.converged()) {
      EXPECT_EQ(a.status, guidance::SolveStatus::MaxIterations);
    }
  }
  EXPECT_GT(unconverged, 0);
}

TEST(UavAgent, AnNmpcSolveWithRoomToConvergeIsReportedAsConverged) {
  Scenario s;
  const std::vector<AgentDecision> d = decisions(s, Law::Nmpc, 6);
  ASSERT_FALSE(d.empty());
  int converged = 0;
  for (const AgentDecision& a : d) converged += a.converged();
  EXPECT_GT(converged, 0);
}

TEST(UavAgent, LvfgAlwaysConverges) {
  Scenario s;
  const std::vector<AgentDecision> d = decisions(s, Law::Lvfg, 6);
  ASSERT_FALSE(d.empty());
  for (const AgentDecision& a : d) EXPECT_TRUE(a.converged());
}

}  // namespace
}  // namespace standoff::cosim
