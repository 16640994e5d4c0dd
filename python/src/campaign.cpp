// mrm_ftc.campaign: a campaign file's episode table as a dict of columns (pandas-ready), the GIL
// released while the episodes run. The columns and their order are those of the CLI's
// episodes.csv (the same result and the same episode_values), so a DataFrame built from the dict
// holds the same numbers as the file.
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "common.hpp"
#include "mrm/campaign/campaign.hpp"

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

py::dict campaign(const py::object& file, std::optional<int> workers) {
  const CampaignSpec spec = load_campaign_file(py::module_::import("os").attr("fspath")(file).cast<std::string>());
  CampaignOptions options;
  if (workers) {
    if (*workers < 1) throw py::value_error("workers: a whole number >= 1 (threads), or None for all cores");
    options.workers = *workers;
  }
  CampaignResult result;
  {
    py::gil_scoped_release release;
    result = run_campaign(spec, options);
  }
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
  return table;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def("campaign", &campaign, py::arg("file"), py::arg("workers") = py::none(),
        "Runs a campaign file (docs/campaigns.md) and returns its episode table as a dict of columns in the\n"
        "order of the CLI's episodes.csv, ready for pandas.DataFrame(table): 'episode' (int64 array),\n"
        "'controller' (list of str), one column per grid/vary key path (float64 array, or list of str for words),\n"
        "then per joint j: rmse{j}, max_abs_e{j} (rad), max_abs_tau{j} (applied, MOTOR side, N m),\n"
        "saturated_fraction{j}, u_total_variation{j} (MOTOR side, N m), rmse_after_fault{j} (rad), and rmse_total\n"
        "(rad, root-sum-square over the joints), diverged (0/1), diverged_at_s (s); NaN where not applicable.\n"
        "workers: threads (None = all cores); the table is the same for any number. Writes no files.\n"
        "Bad input raises mrm_ftc.InputError.");
}

}  // namespace mrm::python
