#pragma once
// Shared by `simulate` and `reproduce`: everything that can fail on bad input happens in
// prepare_run(), before any output exists; execute_run() then writes DIR atomically.
#include <memory>
#include <string>

#include "mrm/scenario.hpp"
#include "mrm/simulator.hpp"

namespace mrm::app {

struct PreparedRun {
  Scenario scenario;
  std::unique_ptr<Simulator> sim;
};

// Loads the scenario; `controller_override` (may be empty) runs another controller type with
// its own default gains (the scenario's gains belong to the scenario's controller).
PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override);

// Runs and writes out_dir/trajectory.csv and out_dir/summary.json (atomically).
RunSummary execute_run(PreparedRun& run, const std::string& out_dir);

}  // namespace mrm::app
