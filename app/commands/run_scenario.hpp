#pragma once
// `simulate` and `validate`: everything that can fail on bad input happens in
// prepare_run(), before any output exists; execute_run() then writes DIR as one transaction.
#include <memory>
#include <string>

#include "mrm/output/output_transaction.hpp"
#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm::app {

struct PreparedRun {
  std::unique_ptr<Simulator> sim;
  const Scenario& scenario() const { return sim->scenario(); }  // as run (controller included)
};

// Loads the scenario and builds its run (make_simulator); `controller_override` (may be empty, or
// the scenario's own type: the scenario's controller with its gains) runs another controller type
// with that type's default gains (the scenario's gains belong to its own controller).
PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override);

// The run that a summary.json records (its provenance block), built again: its scenario file,
// every file it read checked against the recorded SHA-256 (InputError when one changed or is
// gone), its controller as resolved. Running it repeats the recorded run bitwise (rerun.cpp).
PreparedRun prepare_rerun(const std::string& summary_path);

// mrm::write_run() into a transaction on out_dir, committed: DIR holds both files of this run, or is
// left as it was.
RunSummary execute_run(PreparedRun& run, const std::string& out_dir);

}  // namespace mrm::app
