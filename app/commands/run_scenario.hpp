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

// Loads the scenario and builds its run (make_simulator); `controller_override` (may be empty)
// runs another controller type with its own default gains.
PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override);

// mrm::write_run() into a transaction on out_dir, committed: DIR holds both files of this run, or is
// left as it was.
RunSummary execute_run(PreparedRun& run, const std::string& out_dir);

}  // namespace mrm::app
