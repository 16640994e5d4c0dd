// reproduce_study: a study's runs and tables (run_study) plus its figures, in one transaction.
#include "mrm/core/data_dirs.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/study/study.hpp"

namespace mrm {

std::string default_study_file() { return shipped_data_dir("scenarios") + "/paper_study.yaml"; }

StudyResult reproduce_study(const std::string& study_file, const std::string& out_dir, int workers,
                            const StudyRunsDone& on_runs, const StudyProgress& progress) {
  const Study study = load_study_file(study_file);
  return run_study(
      study, out_dir, workers,
      [&](const std::string& staging, const std::vector<StudyRun>& runs) {
        if (on_runs) on_runs(study, runs);
        return study.figures.empty() ||
               run_figure_script("reproduce", "plot_figures.py", staging, {study_file}, "matplotlib, numpy, yaml");
      },
      progress);
}

}  // namespace mrm
