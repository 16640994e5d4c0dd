// `mrm-ftc reproduce --out DIR [--study FILE]`: runs a study (by default the paper's,
// scenarios/paper_study.yaml: Table 1 beside the paper's numbers, the sensitivity table and
// Figures 2-7) and draws its figures with scripts/plot_figures.py.
#include "reproduce.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "data_paths.hpp"
#include "mrm/study.hpp"

namespace mrm::app {

std::string default_study_file() {
  return data_dir("MRM_SCENARIOS_DIR", MRM_SCENARIOS_DIR, MRM_INSTALLED_SCENARIOS_DIR) + "/paper_study.yaml";
}

int run_reproduce(const std::string& out_dir, const std::string& study_arg, int jobs) {
  const auto start = std::chrono::steady_clock::now();
  const std::string study_file = study_arg.empty() ? default_study_file() : study_arg;
  const Study study = load_study_file(study_file);  // bad input fails before any output exists
  // Runs, tables, manifest and figures appear in DIR together (one transaction); without figures
  // the runs and tables are still written (and the exit code says 1).
  const StudyResult result = run_study(study, out_dir, jobs, [&](const std::string& staging, const std::vector<StudyRun>& runs) {
    for (const auto& run : runs) {
      std::string line = fmt::format("  {:<15} {:<9}", run.scenario, run.controller);
      for (const auto& js : run.summary.joints) line += fmt::format(" {:>10.3e}", js.rmse);
      if (run.summary.diverged) line += fmt::format("  DIVERGED at {} s", run.summary.diverged_at);
      fmt::print("{}\n", line);
    }
    const double runs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fmt::print("{} runs in {:.2f} s; tables: {}/{}.md, {}/{}.csv\n", runs.size(), runs_s, out_dir,
               study.tables.front().name, out_dir, study.tables.front().name);
    std::fflush(stdout);
    return study.figures.empty() ||
           run_figure_script("mrm-ftc reproduce", "plot_figures.py", staging, {study_file}, "matplotlib, numpy, yaml");
  });
  if (!result.finished) return 1;
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}reproduce finished in {:.2f} s\n", study.figures.empty() ? "" : "figures written to " + out_dir + "\n",
             total_s);
  return 0;
}

}  // namespace mrm::app
