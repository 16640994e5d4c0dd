// A scenario argument (path or dict) -> a Scenario.
#include <filesystem>

#include "common.hpp"
#include "mrm/io/scenario_file.hpp"

namespace mrm::python {

Scenario load_scenario_arg(const py::object& scenario) {
  if (py::isinstance<py::dict>(scenario)) {
    // The dict as JSON (a subset of YAML; floats in shortest round-trip form, so every number
    // reaches the loader exactly), indented so that a message's line points into
    // json.dumps(scenario, indent=2); relative paths resolve against the working directory.
    const std::string text = py::module_::import("json").attr("dumps")(scenario, py::arg("indent") = 2).cast<std::string>();
    return load_scenario_text(text, "<dict>", std::filesystem::current_path().string());
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
  return load_scenario_file(path);
}

py::array_t<double> to_array(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

}  // namespace mrm::python
