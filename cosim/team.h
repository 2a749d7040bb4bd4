#pragma once
// A team of UAV agents flying one guidance law, and the link between them. One control step:
// every agent senses, all send, each receives what the link delivers, decides, then all fly.
// A control step does not touch the heap: every buffer is sized for the team and the horizon
// when the team is made.
// The scenario's fault removes one UAV at a control step: from then on it neither senses,
// transmits, decides nor flies (it stays where it was lost); the others only notice its silence.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cosim/link.h"
#include "cosim/scenario.h"
#include "cosim/uav_agent.h"
#include "cosim/wind_field.h"

namespace standoff::cosim {

// The module options of agent `id` of a team flying `law`, from the scenario. road_map is the
// run's network for the road tracker (built once per run, shared); without one, tracking.model =
// road tracks with singer. signals are its traffic lights (cosim/run_signals.h), may be null.
AgentConfig agentConfig(const Scenario& s, Law law, int id,
                        std::shared_ptr<const tracking::RoadMap> road_map = nullptr,
                        std::shared_ptr<const tracking::RoadSignals> signals = nullptr);
// The control step at which fault.at_s takes effect; overflow-free (a huge at_s: never).
int64_t faultStep(double fault_at_s, double Ts);

// A law from outside the registry and the name its team is known by (summary.json's
// guidance[name], timeseries.csv's guidance column); see externalLawNameProblem.
struct ExternalLaw {
  std::string name;
  LawFactory make;
};
// Why `name` cannot name an external law's team ("" when it can): it must be a short
// identifier ([A-Za-z_][A-Za-z0-9_]*, at most 32 characters) and not a built-in law's name.
std::string externalLawNameProblem(const std::string& name);

class Team {
 public:
  Team(const Scenario& s, Law law, const std::vector<guidance::UavState>& initial, uint64_t seed,
       std::shared_ptr<const tracking::RoadMap> road_map = nullptr,
       std::shared_ptr<const tracking::RoadSignals> signals = nullptr);
  // A team flying an external law; otherwise the same drive, placement, noise and link as a
  // built-in law's team with the same seed.
  Team(const Scenario& s, const ExternalLaw& law, const std::vector<guidance::UavState>& initial,
       uint64_t seed, std::shared_ptr<const tracking::RoadMap> road_map = nullptr,
       std::shared_ptr<const tracking::RoadSignals> signals = nullptr);

  // The first half of a control step at the true target position: every agent still flying
  // senses, all send, each receives what the link delivers, fuses and predicts (what its law
  // will see: agent(i).lawInput(step)).
  void perceive(int step, const Eigen::Vector2d& target_true);
  // The second half: each law decides on what perceive() found; returns each agent's decision
  // (a lost agent's entry keeps its last one). The agents' states before flying are available
  // through agent(i).state() until fly() is called.
  const std::vector<AgentDecision>& decide(int step);
  // Both halves at once.
  const std::vector<AgentDecision>& decide(int step, const Eigen::Vector2d& target_true) {
    perceive(step, target_true);
    return decide(step);
  }
  // Every agent still flying flies its decision over Ts.
  void fly();
  // The buildings that can hide the car from every agent's radar (radar.occlusion).
  void setBuildings(const std::shared_ptr<const tracking::BuildingMap>& buildings) {
    for (UavAgent& a : agents_) a.setBuildings(buildings);
  }
  // True from the fault's control step on, for the UAV the scenario loses.
  bool lost(int i) const { return lost_[i]; }

  Law law() const { return law_; }
  // The law's name: the registry's, or the external law's own.
  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(agents_.size()); }
  const UavAgent& agent(int i) const { return agents_[i]; }
  double estimationSeconds() const { return estimation_s_; }

 private:
  Team(const Scenario& s, Law law, std::string name, const LawFactory& factory,
       const std::vector<guidance::UavState>& initial, uint64_t seed,
       std::shared_ptr<const tracking::RoadMap> road_map,
       std::shared_ptr<const tracking::RoadSignals> signals);

  Law law_;
  std::string name_;
  std::vector<UavAgent> agents_;
  Link link_;
  WindField wind_;       // the air every agent of the team flies in
  AgentMessage outbox_;  // the message being sent, sized for the horizon once
  std::vector<AgentDecision> decisions_;
  std::vector<bool> lost_;
  int fault_uav_ = -1;
  int64_t fault_step_ = 0;  // first control step without the faulty UAV; may lie past the run
  double estimation_s_ = 0;
  double perceive_s_ = 0;  // wall time of this step's perceive()
};

}  // namespace standoff::cosim
