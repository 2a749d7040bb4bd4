#include "python/chase_binding.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "cosim/callback_law.h"
#include "cosim/errors.h"
#include "cosim/scenario.h"
#include "python/observation.h"

namespace standoff::python {
namespace py = pybind11;

namespace {

// The name the environment's own team flies under (summary.json's guidance["env"]).
constexpr const char* kEnvTeam = "env";

// libsumo runs one simulation per process: a second live chase would share it. The chase that
// holds the simulation now, if any.
const Chase* g_running = nullptr;

cosim::Law builtinLaw(const std::string& name) {
  if (name == "nmpc") return cosim::Law::Nmpc;
  if (name == "lvfg") return cosim::Law::Lvfg;
  throw cosim::InputError("guidance: '" + name + "' is not a built-in law (nmpc, lvfg)");
}

// A command from Python: a pair of finite real numbers. `what` names it in the error.
guidance::Control parseCommand(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) ||
      !py::isinstance<py::sequence>(value))
    throw py::type_error(what + ": expected a pair (u_v, u_omega), got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  const py::sequence pair = py::reinterpret_borrow<py::sequence>(value);
  if (pair.size() != 2)
    throw py::value_error(what + ": expected a pair (u_v, u_omega), got " +
                          std::to_string(pair.size()) + " values");
  guidance::Control command;
  const char* names[2] = {"u_v", "u_omega"};
  for (int i = 0; i < 2; ++i) {
    const py::object item = pair[i];
    if (py::isinstance<py::str>(item) || py::isinstance<py::bool_>(item) ||
        !PyNumber_Check(item.ptr()))
      throw py::type_error(what + ": " + names[i] + " must be a real number, got " +
                           std::string(py::str(py::type::handle_of(item).attr("__name__"))));
    const double x = PyFloat_AsDouble(item.ptr());
    if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    if (!std::isfinite(x)) throw py::value_error(what + ": " + names[i] + " is not finite");
    command(i) = x;
  }
  return command;
}

// A Python callable flown as a law: it gets the observation and returns the command.
cosim::ExternalLaw pythonLaw(const std::string& name, const py::object& law, double Ts) {
  if (!PyCallable_Check(law.ptr()))
    throw py::type_error("laws['" + name + "']: expected a callable, got " +
                         std::string(py::str(py::type::handle_of(law).attr("__name__"))));
  return {name, [name, law, Ts](const cosim::AgentConfig& config) {
            const std::string what =
                "laws['" + name + "'] (UAV " + std::to_string(config.id) + ") returned";
            return std::make_unique<cosim::CallbackLaw>(
                config, [law, Ts, what](const cosim::LawInput& in) {
                  const py::object command = law(observationDict(in, in.step * Ts, true));
                  return parseCommand(command, what);
                });
          }};
}

// Ctrl-C in Python: its handler raises KeyboardInterrupt, which propagates like a law's error.
bool pythonInterrupted() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  return false;
}

}  // namespace

Chase::Chase(ChaseArguments a) : arguments_(std::move(a)) {
  cosim::ChaseRequest& r = request_;
  r.net = arguments_.net;
  r.sumocfg = arguments_.sumocfg;
  r.osm = arguments_.osm;
  r.trajectory = arguments_.trajectory;
  r.target = arguments_.target;
  r.seed = arguments_.seed;
  r.duration_s = arguments_.duration_s;
  r.laws.clear();
  for (const std::string& name : arguments_.guidance) r.laws.push_back(builtinLaw(name));
  for (const std::string& assignment : arguments_.sets)
    cosim::applyOverride(r.scenario, assignment);
  if (arguments_.uavs) r.scenario.uav.count = *arguments_.uavs;
  for (const auto& [key, law] : arguments_.laws) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("laws: the names must be strings");
    r.external_laws.push_back(pythonLaw(
        key.cast<std::string>(), py::reinterpret_borrow<py::object>(law), r.scenario.control.Ts));
  }
  if (arguments_.env_team) {
    env_team_ = static_cast<int>(r.laws.size() + r.external_laws.size());
    r.external_laws.push_back(
        {kEnvTeam, [this](const cosim::AgentConfig& config) {
           return std::make_unique<cosim::CallbackLaw>(
               config, [this, slot = config.id](const cosim::LawInput&) { return actions_[slot]; });
         }});
  }
  r.progress = false;
  r.interrupted = pythonInterrupted;
  r.notice = [](const std::string& note) {
    py::module_::import("sys").attr("stderr").attr("write")("standoff: " + note + "\n");
  };
  if (arguments_.out) {
    r.out_dir = *arguments_.out;
  } else {
    scratch_.emplace("python");
    r.out_dir = (std::filesystem::path(scratch_->path()) / "run").string();
  }
  // Everything the run would refuse is refused here, before SUMO starts or a file is written.
  cosim::validateScenario(r.scenario);
  actions_.assign(r.scenario.uav.count, guidance::Control(0, 0));
}

Chase::~Chase() { close(); }

void Chase::close() {
  session_.reset();
  if (g_running == this) g_running = nullptr;
}

void Chase::start() {
  if (g_running && g_running != this)
    throw std::runtime_error(
        "another chase is running in this process (libsumo runs one simulation per process): "
        "let it finish or call its close() first");
  close();
  done_ = false;
  summary_.clear();
  g_running = this;
  try {
    session_ = std::make_unique<cosim::ChaseSession>(request_);
  } catch (...) {
    close();
    throw;
  }
}

void Chase::end() {
  done_ = true;
  try {
    summary_ = session_->finish().dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  } catch (...) {
    close();
    throw;
  }
  close();
}

std::string Chase::run() {
  start();
  try {
    cosim::ChaseLoop& loop = session_->loop();
    do loop.perceive();
    while (loop.finishStep());
  } catch (...) {
    close();  // DIR is left as it was
    throw;
  }
  end();
  return summary_;
}

py::list Chase::envObservations() const {
  const cosim::Team& team = session_->teams()[env_team_];
  const int step = session_->loop().step();
  const double t = session_->loop().truth().t;
  py::list out;
  for (int i = 0; i < team.size(); ++i) {
    if (team.lost(i)) {
      out.append(py::none());
      continue;
    }
    const cosim::UavAgent& agent = team.agent(i);
    out.append(observationDict(agent.lawInput(step), t, agent.hasEstimate()));
  }
  return out;
}

py::list Chase::reset(std::optional<uint64_t> seed) {
  if (env_team_ < 0) throw std::logic_error("reset() is ChaseEnv's");
  if (seed) request_.seed = *seed;
  start();
  try {
    session_->loop().perceive();
    return envObservations();
  } catch (...) {
    close();
    throw;
  }
}

py::tuple Chase::step(const py::handle& actions) {
  if (!session_) {
    throw std::runtime_error(done_ ? "the chase is over: call reset() to start another"
                                   : "call reset() before step()");
  }
  const int n = static_cast<int>(actions_.size());
  if (py::isinstance<py::str>(actions) || !py::isinstance<py::sequence>(actions))
    throw py::type_error("actions: expected a list of " + std::to_string(n) +
                         " pairs (u_v, u_omega), one per UAV");
  const py::sequence list = py::reinterpret_borrow<py::sequence>(actions);
  if (static_cast<int>(list.size()) != n)
    throw py::value_error("actions: expected " + std::to_string(n) +
                          " pairs (u_v, u_omega), one per UAV, got " + std::to_string(list.size()));
  // All checked before any is used: a bad action changes nothing.
  std::vector<guidance::Control> parsed(n);
  for (int i = 0; i < n; ++i)
    parsed[i] = parseCommand(list[i], "actions[" + std::to_string(i) + "]");
  actions_ = parsed;
  cosim::ChaseLoop& loop = session_->loop();
  py::list observations;
  py::dict info;
  try {
    bool running = loop.finishStep();
    if (running) {
      loop.perceive();
      observations = envObservations();
      // The last step's command is never flown: the chase ends with it, holding these actions.
      if (loop.finalStep()) running = loop.finishStep();
    } else {
      observations = envObservations();
    }
    info["t"] = loop.truth().t;
    info["step"] = loop.step();
    if (!running) {
      info["end"] = loop.result().end_reason;
      end();
    }
  } catch (...) {
    close();
    throw;
  }
  return py::make_tuple(observations, done_, info);
}

}  // namespace standoff::python
