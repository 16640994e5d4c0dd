// mrm_ftc.benchmark: `mrm-ftc benchmark --controller SPEC --suite NAME --out DIR` from Python
// (mrm::run_benchmark, include/mrm/campaign/benchmark.hpp), where the submitted controller may also
// be a Python controller class (python_controller.cpp), which the command line cannot run.
#include <optional>
#include <string>

#include "common.hpp"
#include "mrm/campaign/benchmark.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "python_controller.hpp"

namespace mrm::python {
namespace {

constexpr int kMaxWorkers = 1024;

py::dict benchmark(const py::object& controller, const py::object& out, const std::string& suite,
                   std::optional<int> workers, bool figures, const std::optional<std::string>& name,
                   std::optional<int> lanes) {
  const auto fspath = py::module_::import("os").attr("fspath");
  const bool is_path = py::isinstance<py::str>(controller) || py::hasattr(controller, "__fspath__");
  SubmittedController submitted;
  if (is_path) {
    submitted = submitted_controller(fspath(controller).cast<std::string>());
  } else {
    const SourceLocation where{"mrm_ftc", 0, "controller"};
    const std::string label = name ? *name : py::str(controller.attr("__name__")).cast<std::string>();
    const std::shared_ptr<const ExternalControllerFactory> factory =
        python_controller_factory(controller, label, where);
    submitted.name = label;
    submitted.description = "Python class " + factory->class_name() +
                            (factory->source_file().empty() ? std::string() : " (" + factory->source_file() + ")") +
                            " (its keyword defaults)";
    submitted.spec_for = [factory, where](const Scenario&) { return external_controller_spec(factory, where); };
    // One thread (the GIL): None means 1, another number is refused, as for mrm_ftc.campaign.
    if (workers && *workers != 1)
      throw py::value_error(
          "workers: 1 (or None) with a Python controller, which runs on one thread (the GIL; docs/python.md); got " +
          std::to_string(*workers));
    workers = 1;
  }
  if (name && is_path) submitted.name = *name;
  if (workers && (*workers < 1 || *workers > kMaxWorkers))
    throw py::value_error("workers: a whole number of threads from 1 to " + std::to_string(kMaxWorkers) +
                          ", or None for all cores; got " + std::to_string(*workers));
  BenchmarkJob job;
  job.suite = suite;
  job.out_dir = fspath(out).cast<std::string>();
  job.workers = workers.value_or(0);
  job.figures = figures;
  job.lanes = checked_lanes(lanes);
  BenchmarkJobResult r;
  {
    py::gil_scoped_release release;
    r = run_benchmark(job, submitted);
  }
  py::dict d;
  d["suite"] = suite;
  d["out"] = job.out_dir;
  d["submitted"] = r.submitted;
  d["runs"] = r.runs;
  d["diverged_runs"] = r.diverged_runs;
  d["figures"] = r.figures_written;
  return d;
}

}  // namespace

void bind_benchmark(py::module_& m) {
  m.def("benchmark", &benchmark, py::arg("controller"), py::arg("out"), py::arg("suite") = "standard",
        py::arg("workers") = py::none(), py::arg("figures") = true, py::arg("name") = py::none(),
        py::arg("lanes") = py::none(),
        "benchmark(controller, out, suite='standard', workers=None, figures=True, name=None, lanes=None) -> dict\n"
        "What `mrm-ftc benchmark --controller SPEC --suite SUITE --out OUT` does (docs/benchmark.md): runs the\n"
        "submitted controller on every entry of the suite, on the draws of the committed reference rows, and\n"
        "writes OUT/scorecard.md, scorecard.json, episodes/ and figures/ (one transaction). controller: a\n"
        "Python controller class (constructed Class(joint) per module, its keyword defaults as gains; one\n"
        "thread: workers None or 1), or a str/PathLike SPEC as the command line takes it (a built-in type, a\n"
        "plugin .so, a controller file). name: the rows' controller name (default: the class's __name__ or the\n"
        "SPEC's). Returns {'suite', 'out', 'submitted', 'runs', 'diverged_runs', 'figures'}. Raises\n"
        "mrm_ftc.InputError (nothing written) for bad input. lanes: episodes stepped together per thread, 1 to\n"
        "256 (None = the processor's SIMD width, as the CLI's --lanes; 1 = one at a time); the rows are the same.");
}

}  // namespace mrm::python
