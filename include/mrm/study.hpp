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

#include "mrm/scenario.hpp"
#include "mrm/simulator.hpp"

namespace mrm {

// One controller entry: a plain type (its default gains) or a controller block with a name.
struct StudyController {
  std::string name;       // its runs' directory DIR/SCENARIO/NAME and its name in the CSV tables
                          // and the manifest; unique in the study (default: the type)
  std::string title;      // its row label in the Markdown tables, e.g. "PID-SMC" (default: the name)
  ControllerSpec spec;    // type, preset, gains, options (read_controller_block)
};

struct StudyTable {
  std::string name;   // writes NAME.csv and NAME.md
  std::string title;  // the Markdown heading
};

struct StudyScenario {
  std::string name;   // the runs' directory DIR/NAME/CONTROLLER and its name in the tables
  std::string file;   // as written in the study (shown in the tables and the manifest)
  std::string path;   // resolved against the study file's directory
  std::string title;  // its section heading in the table
  std::string table;  // the StudyTable it belongs to
  std::string paper;  // the published column it is compared with ("" = none)
  Scenario scenario;  // loaded and checked
};

// One figure that scripts/plot_figures.py draws from the runs (it reads them from the study file).
struct StudyFigure {
  std::string name;        // DIR/NAME.png and DIR/NAME.svg
  std::string kind;        // observer (Fig. 2), tracking, errors or inputs
  std::string scenario;    // a StudyScenario name
  std::string controller;  // observer only: whose observer (a StudyController name)
  std::vector<std::string> controllers;  // the others: the entries drawn (names; empty = all)
  std::string title;
};

struct Study {
  std::string file;
  std::vector<StudyController> controllers;  // in table order
  std::vector<StudyTable> tables;
  std::vector<StudyScenario> scenarios;      // in run and table order
  // published RMSE (rad): column -> controller type -> one value per joint (every entry of that
  // type is compared with it)
  std::map<std::string, std::map<std::string, std::vector<double>>> published;
  std::vector<StudyFigure> figures;
};

// Loads and checks a study file and every scenario it names. Throws InputError.
Study load_study_file(const std::string& path);

struct StudyRun {
  std::string scenario, controller;  // names
  RunSummary summary;
};

// Called after the runs, tables and manifest are written and before they are committed, with
// the transaction's staging directory (which becomes DIR) and the runs; `mrm-ftc reproduce`
// draws the figures there. Its result is StudyResult::finished.
using StudyFinish = std::function<bool(const std::string& staging_dir, const std::vector<StudyRun>& runs)>;

struct StudyResult {
  std::vector<StudyRun> runs;  // scenario-major, controllers in the study's order
  bool finished = true;        // what `finish` returned
};

// Runs every scenario with every controller entry (its spec) on `workers` threads (0 = one
// per core) and writes out_dir as one transaction (OutputTransaction): SCENARIO/CONTROLLER/
// {trajectory.csv,summary.json}, each table's NAME.csv and NAME.md, and manifest.json (what the
// figure script reads). Bad input throws InputError before anything is written.
StudyResult run_study(const Study& study, const std::string& out_dir, int workers = 0, const StudyFinish& finish = {});

// The paper's study: shipped_data_dir("scenarios")/paper_study.yaml (mrm/data_dirs.hpp).
std::string default_study_file();

// What `mrm-ftc reproduce` and mrm_ftc.reproduce do: loads the study file (bad input throws
// InputError before anything is written), runs it as run_study does, calls `on_runs` with the study
// and its runs, then draws the study's figures with scripts/plot_figures.py into the staging directory,
// so that runs, tables, manifest and figures appear in out_dir together. When the figures cannot
// be made (no Python with matplotlib, numpy and yaml; the script failed) the rest is still
// written and StudyResult::finished is false (the message is on stderr).
using StudyRunsDone = std::function<void(const Study& study, const std::vector<StudyRun>& runs)>;
StudyResult reproduce_study(const std::string& study_file, const std::string& out_dir, int workers = 0,
                            const StudyRunsDone& on_runs = {});

}  // namespace mrm
