// standoff._core: the compiled half of the Python package (python/standoff/ is the other).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cosim/errors.h"
#include "cosim/scenario.h"
#include "cosim/traffic_source.h"
#include "python/chase_binding.h"

namespace py = pybind11;
using standoff::python::Chase;
using standoff::python::ChaseArguments;

PYBIND11_MODULE(_core, m) {
  m.doc() = "standoff's chase loop (use the standoff package, not this module)";

  // The program's error kinds (docs/contract.md's exit statuses 2, 3, 4 and 130).
  static py::exception<standoff::cosim::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<standoff::cosim::SimulationError> simulation_error(m, "SimulationError",
                                                                          PyExc_RuntimeError);
  static py::exception<standoff::cosim::OutputError> output_error(m, "OutputError", PyExc_OSError);
  // The same kinds, in the same order, as `standoff run` maps to its exit statuses
  // (app/run_command.cpp); py::exception only declares the types.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const standoff::cosim::ScenarioError& e) {
      input_error(e.what());  // a bad `set` key or value is bad input, as on the command line
    } catch (const standoff::cosim::InputError& e) {
      input_error(e.what());
    } catch (const standoff::cosim::SimulationError& e) {
      simulation_error(e.what());
    } catch (const standoff::cosim::OutputError& e) {
      output_error(e.what());
    } catch (const standoff::cosim::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  py::class_<Chase>(m, "Chase")
      .def(py::init([](std::string net, std::string sumocfg, std::string osm,
                       std::string trajectory, std::string target, uint64_t seed, double duration,
                       std::vector<std::string> guidance, std::optional<int> uavs,
                       std::vector<std::string> sets, std::optional<std::string> out, py::dict laws,
                       bool env_team) {
             ChaseArguments a;
             a.net = std::move(net);
             a.sumocfg = std::move(sumocfg);
             a.osm = std::move(osm);
             a.trajectory = std::move(trajectory);
             a.target = std::move(target);
             a.seed = seed;
             a.duration_s = duration;
             a.guidance = std::move(guidance);
             a.uavs = uavs;
             a.sets = std::move(sets);
             a.out = std::move(out);
             a.laws = std::move(laws);
             a.env_team = env_team;
             return std::make_unique<Chase>(std::move(a));
           }),
           py::arg("net"), py::arg("sumocfg"), py::arg("osm"), py::arg("trajectory"),
           py::arg("target"), py::arg("seed"), py::arg("duration"), py::arg("guidance"),
           py::arg("uavs"), py::arg("sets"), py::arg("out"), py::arg("laws"), py::arg("env_team"))
      .def("run", &Chase::run)
      .def("reset", &Chase::reset, py::arg("seed") = py::none())
      .def("step", &Chase::step, py::arg("actions"))
      .def("summary", &Chase::summary)
      .def("close", &Chase::close)
      .def_property_readonly("uav_count", &Chase::uavCount)
      .def_property_readonly("period", &Chase::period);
}
