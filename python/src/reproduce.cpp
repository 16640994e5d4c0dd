// mrm_ftc.reproduce: a study (by default the paper's) run as `mrm-ftc reproduce` runs it
// (mrm::reproduce_study), the GIL released meanwhile; returns what the CLI prints.
#include <optional>
#include <string>

#include "common.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/study/study.hpp"

namespace mrm::python {
namespace {

py::dict reproduce(const py::object& out, const std::optional<py::object>& study, std::optional<int> workers) {
  const auto fspath = py::module_::import("os").attr("fspath");
  const std::string out_dir = fspath(out).cast<std::string>();
  const std::string study_file = study ? fspath(*study).cast<std::string>() : default_study_file();
  if (workers && (*workers < 1 || *workers > kMaxWorkers))
    throw py::value_error("workers: a whole number of threads from 1 to " + std::to_string(kMaxWorkers) +
                          ", or None for all cores; got " + std::to_string(*workers));
  StudyResult result;
  {
    py::gil_scoped_release release;
    result = reproduce_study(study_file, out_dir, workers.value_or(0));
  }
  py::list runs;
  for (const StudyRun& run : result.runs) {
    py::dict r;
    r["scenario"] = run.scenario;
    r["controller"] = run.controller;
    py::list rmse;
    for (const auto& js : run.summary.joints) rmse.append(js.rmse);
    r["rmse_rad"] = rmse;
    r["diverged"] = run.summary.diverged;
    runs.append(r);
  }
  py::dict d;
  d["study"] = study_file;
  d["out"] = out_dir;
  d["runs"] = runs;
  d["figures"] = result.finished;
  return d;
}

}  // namespace

void bind_reproduce(py::module_& m) {
  m.def("reproduce", &reproduce, py::arg("out"), py::arg("study") = py::none(), py::arg("workers") = py::none(),
        "Reruns a study as `mrm-ftc reproduce --out OUT [--study STUDY]` does (the same files, docs/reproduction.md):\n"
        "by default the paper's (scenarios/paper_study.yaml): Table 1 beside the paper's numbers, the sensitivity\n"
        "table and Figures 2-7, written to OUT as one transaction (OUT new, empty, or written by mrm-ftc).\n"
        "Returns {'study': path, 'out': path, 'runs': [{'scenario', 'controller', 'rmse_rad' (list, rad, per\n"
        "joint), 'diverged'}], 'figures': bool}; figures is False (and the reason on stderr) when no Python with\n"
        "matplotlib, numpy and yaml was found for scripts/plot_figures.py; the runs and tables are written anyway.\n"
        "workers: threads (None = all cores); the files are the same for any number. Bad input raises\n"
        "mrm_ftc.InputError before anything is written.");
}

}  // namespace mrm::python
