#pragma once
// Shared by the parts of the mrm_ftc module: how a scenario argument (a path or a dict) becomes
// a Scenario, and how C++ vectors become NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "mrm/campaign/campaign.hpp"
#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm::python {

namespace py = pybind11;

// Numbers from Python as numbers only: an int or float (or an array of them), never a str, bytes
// or bool that numpy's cast would turn into one. `what` names the argument in the ValueError.
inline py::array_t<double, py::array::c_style | py::array::forcecast> numbers_only(const py::handle& obj,
                                                                                   const std::string& what) {
  const py::array raw = py::array::ensure(obj);
  const char kind = raw ? raw.dtype().kind() : '?';
  if (!raw || (kind != 'i' && kind != 'u' && kind != 'f'))
    throw py::value_error(what + ": numbers (int or float); got " +
                          std::string(py::str(py::type::of(obj).attr("__name__"))) +
                          (raw ? " of dtype " + std::string(py::str(raw.dtype())) : std::string()));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
}

// lanes= of campaign, tune and benchmark: episodes (runs) per lockstep batch on each thread,
// 1 .. kMaxLanes (docs/performance.md, "Episodes in lockstep"); None: the processor's lane width,
// as the command line's default. The outputs are the same bytes for any value.
inline int checked_lanes(const std::optional<int>& lanes) {
  if (lanes && (*lanes < 1 || *lanes > kMaxLanes))
    throw py::value_error("lanes: a whole number of episodes per batch from 1 to " + std::to_string(kMaxLanes) +
                          ", or None for the processor's SIMD width; got " + std::to_string(*lanes));
  return lanes ? *lanes : lane_width();
}

// `scenario` is a path (str or os.PathLike) or a dict with the scenario file's schema (paths in
// it relative to the working directory). Throws InputError; for a dict, its file is kDictLabel
// and its lines are those of json.dumps(scenario, indent=2).
inline constexpr const char* kDictLabel = "<scenario dict>";
Scenario load_scenario_arg(const py::object& scenario);

// A ready simulator for the scenario; controller empty = the scenario's controller.
std::unique_ptr<Simulator> make_simulator_for(const Scenario& scenario, const std::string& controller);

// A fresh 1-D float64 array holding a copy of v.
py::array_t<double> to_array(const Eigen::VectorXd& v);

// Registers mrm_ftc.InputError and the translation of mrm::InputError into it.
void bind_input_error(py::module_& m);
void bind_simulate(py::module_& m);
void bind_simulator(py::module_& m);
void bind_controllers(py::module_& m);
void bind_campaign(py::module_& m);
void bind_reproduce(py::module_& m);
void bind_python_controller(py::module_& m);
void bind_benchmark(py::module_& m);

}  // namespace mrm::python
