#pragma once
// A study file (docs/file_formats.md, "Study file") as parsed and checked, with every scenario it
// names loaded: controllers, scenarios, tables, published numbers, figures. The study layer
// (mrm/study/study.hpp) runs it.
#include <map>
#include <string>
#include <vector>

#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// One controller entry: a plain type (its default gains) or a controller block with a name.
struct StudyController {
  std::string name;     // its runs' directory DIR/SCENARIO/NAME and its name in the CSV tables
                        // and the manifest; unique in the study (default: the type)
  std::string title;    // its row label in the Markdown tables, e.g. "PID-SMC" (default: the name)
  ControllerSpec spec;  // type, preset, gains, options (read_controller_block)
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
  std::string name;                      // DIR/NAME.png and DIR/NAME.svg
  std::string kind;                      // observer (Fig. 2), tracking, errors or inputs
  std::string scenario;                  // a StudyScenario name
  std::string controller;                // observer only: whose observer (a StudyController name)
  std::vector<std::string> controllers;  // the others: the entries drawn (names; empty = all)
  std::string title;
};

struct Study {
  std::string file;
  std::vector<StudyController> controllers;  // in table order
  std::vector<StudyTable> tables;
  std::vector<StudyScenario> scenarios;  // in run and table order
  // published RMSE (rad): column -> controller type -> one value per joint (every entry of that
  // type is compared with it)
  std::map<std::string, std::map<std::string, std::vector<double>>> published;
  std::vector<StudyFigure> figures;
  // The study file's own digest (each scenario's files are in its Scenario::sources).
  std::vector<SourceDigest> sources;
};

// Loads and checks a study file and every scenario it names. Throws InputError.
Study load_study_file(const std::string& path);

}  // namespace mrm
