#pragma once
// Shared by the parts of the mrm_ftc module: how a scenario argument (a path or a dict) becomes
// a Scenario, and how C++ vectors become NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <memory>
#include <string>

#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm::python {

namespace py = pybind11;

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

}  // namespace mrm::python
