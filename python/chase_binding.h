#pragma once
// The chase as the Python package drives it (python/standoff/__init__.py wraps it as
// standoff.run and standoff.ChaseEnv): the same ChaseRequest and ChaseSession as
// `standoff run`, with Python callables flown as laws (cosim/callback_law.h) and, for the
// environment, one team whose commands are handed in step by step.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/chase.h"
#include "cosim/scratch_dir.h"

namespace standoff::python {

// The keyword arguments of standoff.run / ChaseEnv, already type-checked by the package.
struct ChaseArguments {
  std::string net, sumocfg, osm, trajectory, target;
  uint64_t seed = 0;
  double duration_s = 600;
  std::vector<std::string> guidance{"nmpc", "lvfg"};
  std::optional<int> uavs;
  std::vector<std::string> sets;  // "key=value", the value in YAML (JSON) syntax
  std::optional<std::string> out;
  pybind11::dict laws;    // name -> callable(observation) -> (u_v, u_omega)
  bool env_team = false;  // ChaseEnv: one more team, "env", flown by step(actions)
};

class Chase {
 public:
  // Builds and validates the request (ValueError-kind errors, as standoff.InputError).
  explicit Chase(ChaseArguments arguments);
  ~Chase();
  Chase(const Chase&) = delete;
  Chase& operator=(const Chase&) = delete;

  // Runs the whole chase; returns summary.json's text.
  std::string run();
  // ChaseEnv: starts (or restarts) the chase, seed replaced when given; returns the env team's
  // observations at t = 0 (None for a lost UAV).
  pybind11::list reset(std::optional<uint64_t> seed);
  // ChaseEnv: flies the actions ([(u_v, u_omega)] by slot) and returns (observations, done,
  // info); once done, summary() has the chase's summary.
  pybind11::tuple step(const pybind11::handle& actions);
  // summary.json's text once the chase has ended; empty before.
  const std::string& summary() const { return summary_; }
  int uavCount() const { return request_.scenario.uav.count; }
  double period() const { return request_.scenario.control.Ts; }
  // Ends the chase without outputs (DIR as it was) and releases SUMO.
  void close();

 private:
  void start();
  pybind11::list envObservations() const;
  void end();

  ChaseArguments arguments_;
  cosim::ChaseRequest request_;
  std::optional<cosim::ScratchDir> scratch_;  // out=None: the run folder lives here
  std::unique_ptr<cosim::ChaseSession> session_;
  int env_team_ = -1;
  std::vector<guidance::Control> actions_;  // the env team's commands, by slot
  bool done_ = false;
  std::string summary_;
};

}  // namespace standoff::python
