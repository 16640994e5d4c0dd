// mrm_ftc.simulate: a whole run, the GIL released while the C++ runs; the trajectory captured
// as arrays through the CSV writer's column definition (TrajectoryColumns).
#include <cmath>
#include <vector>

#include "common.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/trajectory_columns.hpp"
#include "python_controller.hpp"

namespace mrm::python {
namespace {

// Rows kept in memory, row after row; buffers sized in begin() for the whole run.
class ArraySink final : public TrajectorySink {
 public:
  explicit ArraySink(std::size_t expected_rows) : expected_rows_(expected_rows) {}
  void begin(const Simulator& sim) override {
    columns_ = TrajectoryColumns(sim);
    values_.clear();
    values_.reserve(expected_rows_ * columns_.size());
  }
  void row(const Simulator& sim) override {
    const std::size_t at = values_.size();
    values_.resize(at + columns_.size());  // within the reserved capacity: no allocation
    columns_.fill(sim, values_.data() + at);
  }
  void end(const Simulator&) override {}

  // {column name: 1-D float64 array}, in the CSV's column order.
  py::dict arrays() const {
    py::dict d;
    const std::size_t cols = columns_.size();
    const std::size_t rows = cols ? values_.size() / cols : 0;
    for (std::size_t c = 0; c < cols; ++c) {
      py::array_t<double> a(static_cast<py::ssize_t>(rows));
      double* out = a.mutable_data();
      for (std::size_t r = 0; r < rows; ++r) out[r] = values_[r * cols + c];
      d[py::str(columns_.names()[c])] = a;
    }
    return d;
  }

 private:
  std::size_t expected_rows_;
  TrajectoryColumns columns_;
  std::vector<double> values_;
};

struct SimulationResult {
  py::dict summary;
  py::dict trajectory;
};

SimulationResult simulate(const py::object& scenario_arg, const py::object& controller) {
  Scenario scenario = load_scenario_arg(scenario_arg);
  std::unique_ptr<Simulator> sim;
  if (controller.is_none() || py::isinstance<py::str>(controller)) {
    sim = make_simulator_for(scenario, controller.is_none() ? "" : controller.cast<std::string>());
  } else {
    // A Python class: it binds the scenario's `type: python` block (with its gains), or replaces
    // the scenario's controller with its default gains.
    const SourceLocation where{"mrm_ftc", 0, "controller"};
    const auto factory = python_controller_factory(controller, "controller", where);
    if (scenario.controller.type == kExternalControllerType)
      bind_external(scenario.controller, factory);
    else
      scenario.controller = external_controller_spec(factory, where);
    sim = make_simulator(scenario);
  }
  const long periods = std::lround(scenario.simulation.duration / scenario.simulation.control_period);
  ArraySink sink(static_cast<std::size_t>(periods / scenario.output.every + 1));
  RunSummary summary;
  std::string summary_text;
  {
    py::gil_scoped_release release;
    summary = sim->run(&sink);
    summary_text = summary_json_text(summary, *sim);
  }
  SimulationResult r;
  r.summary = py::module_::import("json").attr("loads")(summary_text);
  r.trajectory = sink.arrays();
  return r;
}

}  // namespace

void bind_simulate(py::module_& m) {
  py::class_<SimulationResult>(m, "SimulationResult", "The outcome of mrm_ftc.simulate().")
      .def_readonly(
          "summary", &SimulationResult::summary,
          "dict: the content of summary.json (steps, duration_s, diverged, diverged_at_s, wall_time_s,\n"
          "per-joint rmse_rad / max_abs_error_rad (rad, e = q - q_ref), max_abs_tau_Nm (applied, MOTOR side,\n"
          "N m), saturated_fraction, u_total_variation_Nm (MOTOR side, N m)).")
      .def_readonly(
          "trajectory", &SimulationResult::trajectory,
          "dict[str, numpy.ndarray]: the trajectory.csv columns as 1-D float64 arrays, every row the CLI\n"
          "writes (one every output.every control periods, t = 0 included): t (s); per joint j = 1..n\n"
          "q{j} (rad), dq{j} (rad/s), u{j} (commanded, MOTOR side N m), tau{j} (applied, MOTOR side N m),\n"
          "tau_s{j} (torque sensor, JOINT side N m), d{j} (disturbance, MOTOR side N m); with a reference\n"
          "q_ref{j} (rad), dq_ref{j} (rad/s), e{j} = q - q_ref (rad); then the controller's diagnostics\n"
          "(e.g. s{j}, omega_hat{j}) and, with an observer, upsilon{j} (rad/s^2). pandas.DataFrame(it) works.")
      .def("__repr__", [](const SimulationResult& r) {
        return "<mrm_ftc.SimulationResult: " + std::to_string(r.trajectory.size()) + " columns>";
      });
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("controller") = py::none(),
        "simulate(scenario, controller=None) -> SimulationResult\n\n"
        "Runs a scenario as `mrm-ftc simulate` does (bitwise the same numbers), without writing files.\n\n"
        "scenario: a scenario file's path, or a dict with the same schema (docs/file_formats.md; relative\n"
        "  paths in a dict, e.g. `robot:`, are relative to the working directory).\n"
        "controller: None for the scenario's controller with its gains, a type name from\n"
        "  controller_types() to run that controller with its default gains (the CLI's --controller), or a\n"
        "  Python controller class, built as Class(joint) per module (docs/python.md): with the scenario's\n"
        "  gains if its controller is `type: python`, else with the class's defaults.\n"
        "Raises InputError on bad input. The GIL is released while the simulation runs, so threads\n"
        "running simulate() at once run in parallel. A run that diverges is not an error: see\n"
        "summary['diverged'].");
}

}  // namespace mrm::python
