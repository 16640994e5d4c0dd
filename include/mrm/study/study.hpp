#pragma once
// A study: a set of scenarios, each run with each of a set of controllers, whose RMSE is tabled
// beside published numbers (the paper's Table 1) and whose runs the figure script draws. The
// paper's study is scenarios/paper_study.yaml, run by `mrm-ftc reproduce`; the file format is in
// docs/file_formats.md ("Study file").
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mrm/io/study_file.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm {

struct StudyRun {
  std::string scenario, controller;  // names
  RunSummary summary;
};

// Called after the runs, tables and manifest are written and before they are committed, with
// the transaction's staging directory (which becomes DIR) and the runs; `mrm-ftc reproduce`
// draws the figures there. Its result is StudyResult::finished.
using StudyFinish = std::function<bool(const std::string& staging_dir, const std::vector<StudyRun>& runs)>;

// Called after each run has finished, with the number finished and the total; from the worker
// threads, one call at a time (run_study serializes them). `mrm-ftc reproduce` shows progress.
using StudyProgress = std::function<void(std::size_t done, std::size_t total)>;

struct StudyResult {
  std::vector<StudyRun> runs;  // scenario-major, controllers in the study's order
  bool finished = true;        // what `finish` returned
};

// Runs every scenario with every controller entry (its spec) on `workers` threads (0 = one
// per core) and writes out_dir as one transaction (OutputTransaction): SCENARIO/CONTROLLER/
// {trajectory.csv,summary.json}, each table's NAME.csv and NAME.md, and manifest.json (what the
// figure script reads). Bad input throws InputError before anything is written.
StudyResult run_study(const Study& study, const std::string& out_dir, int workers = 0, const StudyFinish& finish = {},
                      const StudyProgress& progress = {});

// The paper's study: shipped_data_dir("scenarios")/paper_study.yaml (mrm/core/data_dirs.hpp).
std::string default_study_file();

// What `mrm-ftc reproduce` and mrm_ftc.reproduce do: loads the study file (bad input throws
// InputError before anything is written), runs it as run_study does, calls `on_runs` with the study
// and its runs, then draws the study's figures with scripts/plot_figures.py into the staging directory,
// so that runs, tables, manifest and figures appear in out_dir together. When the figures cannot
// be made (no Python with matplotlib, numpy and yaml; the script failed) the rest is still
// written and StudyResult::finished is false (the message is on stderr).
using StudyRunsDone = std::function<void(const Study& study, const std::vector<StudyRun>& runs)>;
StudyResult reproduce_study(const std::string& study_file, const std::string& out_dir, int workers = 0,
                            const StudyRunsDone& on_runs = {}, const StudyProgress& progress = {});

}  // namespace mrm
