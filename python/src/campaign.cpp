// mrm_ftc.campaign: a campaign file's episode table as a dict of columns (pandas-ready), the GIL
// released while the episodes run. The columns and their order are those of the CLI's
// episodes.csv (the same result and the same episode_values), so a DataFrame built from the dict
// holds the same numbers as the file.
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/campaign/job.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/tuning/job.hpp"
#include "python_controller.hpp"

namespace mrm::python {
namespace {

// A column of parameter values: floats when every value is a number, else the words as str.
py::object parameter_column(const std::vector<std::vector<std::string>>& values, std::size_t c) {
  std::vector<double> numbers;
  numbers.reserve(values.size());
  for (const auto& row : values) {
    const std::string& v = row[c];
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) {
      py::list words;
      for (const auto& r : values) words.append(py::str(r[c]));
      return words;
    }
    numbers.push_back(x);
  }
  return py::array_t<double>(static_cast<py::ssize_t>(numbers.size()), numbers.data());
}

int checked_workers(std::optional<int> workers) {
  if (workers && (*workers < 1 || *workers > kMaxWorkers))
    throw py::value_error("workers: a whole number of threads from 1 to " + std::to_string(kMaxWorkers) +
                          ", or None for all cores; got " + std::to_string(*workers));
  return workers.value_or(0);
}

py::dict episode_table(const CampaignSpec& spec, const CampaignResult& result);

// Without `out`: the table only (no files). With `out`: what `mrm-ftc campaign FILE --out OUT`
// does (mrm::run_campaign_job: the same files, resume and figures), and the same table.
// Python controllers run on one thread (the GIL): workers None means 1 with them, another number
// than 1 is refused (docs/python.md).
int workers_with(const ExternalControllers& external, std::optional<int> workers) {
  if (external.empty()) return checked_workers(workers);
  if (workers && *workers != 1)
    throw py::value_error(
        "workers: 1 (or None) with Python controllers, which run on one thread (the GIL; "
        "docs/python.md); got " +
        std::to_string(*workers));
  return 1;
}

py::dict campaign(const py::object& file, std::optional<int> workers, const std::optional<py::object>& out, bool resume,
                  bool figures, const py::object& controllers, std::optional<int> lanes) {
  const auto fspath = py::module_::import("os").attr("fspath");
  const std::string path = fspath(file).cast<std::string>();
  const ExternalControllers external = python_controllers(controllers, "controllers");
  const int threads = workers_with(external, workers);
  const int batch = checked_lanes(lanes);
  const SourceLocation where{"mrm_ftc", 0, "controllers"};
  if (!out && resume) throw py::value_error("resume: only with out (the journal is beside OUT)");
  if (out) {
    CampaignJob job{path, fspath(*out).cast<std::string>(), threads, resume, figures, false, external, where};
    job.lanes = batch;
    CampaignJobResult r;
    {
      py::gil_scoped_release release;
      r = run_campaign_job(job);
    }
    return episode_table(r.spec, r.result);
  }
  CampaignSpec spec = load_campaign_file(path);
  bind_external_controllers(spec, external, where);
  CampaignOptions options;
  options.workers = threads;
  options.lanes = batch;
  CampaignResult result;
  {
    py::gil_scoped_release release;
    result = run_campaign(spec, options);
  }
  return episode_table(spec, result);
}

// mrm::run_tuning_job, as `mrm-ftc tune FILE --out OUT` runs it; returns each controller's best.
py::dict tune(const py::object& file, const py::object& out, std::optional<int> workers, bool figures,
              const py::object& controllers, std::optional<int> lanes) {
  const auto fspath = py::module_::import("os").attr("fspath");
  const ExternalControllers external = python_controllers(controllers, "controllers");
  TuningJob job{fspath(file).cast<std::string>(), fspath(out).cast<std::string>(), workers_with(external, workers),
                figures, external};
  job.lanes = checked_lanes(lanes);
  TuningJobResult r;
  {
    py::gil_scoped_release release;
    r = run_tuning_job(job);
  }
  py::dict best;
  for (std::size_t c = 0; c < r.spec.controllers.size(); ++c) {
    const TuningController& tc = r.spec.controllers[c];
    const Evaluation& ev = r.result.controllers[c].history[r.result.controllers[c].best];
    py::dict gains;
    for (std::size_t k = 0; k < tc.tuned.size(); ++k) gains[py::str(tc.tuned[k].name)] = ev.gains[k];
    py::dict d;
    d["gains"] = gains;
    d["objectives"] = ev.objectives;
    d["evaluations"] = r.result.controllers[c].history.size();
    best[py::str(tc.name)] = d;
  }
  py::dict d;
  d["file"] = job.file;
  d["out"] = job.out_dir;
  d["controllers"] = best;
  d["figures"] = r.figures_written;
  return d;
}

py::dict episode_table(const CampaignSpec& spec, const CampaignResult& result) {
  const std::size_t rows = result.rows.size();
  std::vector<long long> episode(rows);
  py::list controller;
  std::vector<std::vector<std::string>> values(rows);
  const std::vector<std::string> metrics = metric_columns(result.dof);
  std::vector<std::vector<double>> metric_values(metrics.size(), std::vector<double>(rows));
  for (std::size_t r = 0; r < rows; ++r) {
    const EpisodeRow& row = result.rows[r];
    episode[r] = row.episode;
    controller.append(py::str(result.controllers[row.controller]));
    // An episode's values are the same for all its controllers' rows (they come first, in order).
    values[r] = row.controller == 0 ? episode_values(spec, row.episode) : values[r - 1];
    const std::vector<double> metric = metric_row(row.metrics);
    for (std::size_t m = 0; m < metrics.size(); ++m) metric_values[m][r] = metric[m];
  }
  py::dict table;
  table["episode"] = py::array_t<long long>(static_cast<py::ssize_t>(rows), episode.data());
  table["controller"] = controller;
  for (std::size_t c = 0; c < result.parameter_columns.size(); ++c)
    table[py::str(result.parameter_columns[c])] = parameter_column(values, c);
  for (std::size_t m = 0; m < metrics.size(); ++m)
    table[py::str(metrics[m])] = py::array_t<double>(static_cast<py::ssize_t>(rows), metric_values[m].data());
  py::list cause;  // episodes.csv's diverged_cause: the cause's word when diverged, else ""
  for (const EpisodeRow& row : result.rows)
    cause.append(py::str(row.metrics.diverged ? divergence_cause_name(row.metrics.diverged_cause) : ""));
  table["diverged_cause"] = cause;
  return table;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def("campaign", &campaign, py::arg("file"), py::arg("workers") = py::none(), py::arg("out") = py::none(),
        py::arg("resume") = false, py::arg("figures") = true, py::arg("controllers") = py::none(),
        py::arg("lanes") = py::none(),
        "Runs a campaign file (docs/campaigns.md) and returns its episode table as a dict of columns in the\n"
        "order of the CLI's episodes.csv, ready for pandas.DataFrame(table): 'episode' (int64 array),\n"
        "'controller' (list of str), one column per grid/vary key path (float64 array, or list of str for words),\n"
        "then per joint j: rmse{j}, max_abs_e{j} (rad), max_abs_tau{j} (applied, MOTOR side, N m),\n"
        "saturated_fraction{j}, u_total_variation{j} (MOTOR side, N m), rmse_after_fault{j} (rad),\n"
        "peak_e_after_fault{j} (rad), recovery_time_s{j} (s, inf = never), control_effort{j} (N^2 m^2 s), and "
        "rmse_total\n"
        "(rad, root-sum-square over the joints), diverged (0/1), diverged_at_s (s), diverged_cause (list of str, \"\" "
        "when not diverged); NaN where not applicable.\n"
        "workers: threads (None = all cores); the table is the same for any number. Without out it writes no\n"
        "files; with out it does what `mrm-ftc campaign FILE --out OUT [--resume] [--no-figures]` does (OUT's\n"
        "episodes.csv, summary.json, summary.md, figures/, one transaction; resume goes on from an interrupted\n"
        "run's journal) and returns the same table. Bad input raises mrm_ftc.InputError before anything is written.\n"
        "controllers: {name: Class} of Python controller classes (docs/python.md): a `type: python` entry of the\n"
        "file named `name` runs Class with the entry's gains; every other class runs beside the file's controllers\n"
        "(on the same draws, its default gains), its rows named `name`. With them the campaign runs on one thread:\n"
        "workers None or 1 (another number is a ValueError).\n"
        "lanes: episodes stepped together per thread, 1 to 256 (None = the processor's SIMD width in doubles, as\n"
        "the CLI's --lanes; 1 = one at a time); the table and files are the same bytes for any value.");
  m.def("tune", &tune, py::arg("file"), py::arg("out"), py::arg("workers") = py::none(), py::arg("figures") = true,
        py::arg("controllers") = py::none(), py::arg("lanes") = py::none(),
        "Tunes as `mrm-ftc tune FILE --out OUT [--no-figures]` does (docs/tuning.md: the same files in OUT, one\n"
        "transaction). Returns {'file', 'out', 'controllers': {name: {'gains': {gain: value}, 'objectives': [...],\n"
        "'evaluations': n}}, 'figures': bool}: each controller's best evaluation. workers: threads (None = all\n"
        "cores); the files are the same for any number. Bad input raises mrm_ftc.InputError before anything runs.\n"
        "controllers: {name: Class} of Python controller classes, each bound to the file's `type: python` entry\n"
        "of that name (its `tune` ranges name the class's keyword gains); with them workers is None or 1.\n"
        "lanes: (candidate, episode) runs stepped together per thread, 1 to 256 (None = the processor's SIMD\n"
        "width, as the CLI's --lanes; 1 = one at a time); the files are the same bytes for any value.");
}

}  // namespace mrm::python
