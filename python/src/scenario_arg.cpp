// A scenario argument (path or dict) -> a Scenario, and the simulator built from it.
#include "common.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm::python {

Scenario load_scenario_arg(const py::object& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    // The dict as JSON (a subset of YAML; floats in shortest round-trip form, so every number
    // reaches the loader exactly), indented so that a message's line points into
    // json.dumps(scenario, indent=2).
    const std::string text =
        py::module_::import("json").attr("dumps")(scenario, py::arg("indent") = 2).cast<std::string>();
    // Loaded from memory: nothing is written; relative paths resolve against the working
    // directory, and messages name the dict by kDictLabel with lines of the indented JSON.
    return load_scenario_text(text, kDictLabel, "");
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
  return load_scenario_file(path);
}

std::unique_ptr<Simulator> make_simulator_for(const Scenario& scenario, const std::string& controller) {
  // Another type runs with its default gains (as the CLI's --controller); errors name the argument.
  return make_simulator(scenario, controller, SourceLocation{"mrm_ftc", 0, "controller"});
}

py::array_t<double> to_array(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

}  // namespace mrm::python
