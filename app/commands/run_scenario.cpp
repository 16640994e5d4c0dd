#include "run_scenario.hpp"

#include "mrm/io/scenario_file.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm::app {

PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override) {
  return PreparedRun{make_simulator(load_scenario_file(scenario_path), controller_override)};
}

RunSummary execute_run(PreparedRun& run, const std::string& out_dir) {
  OutputTransaction out(out_dir);
  RunSummary summary = write_run(*run.sim, out);
  out.commit();
  return summary;
}

}  // namespace mrm::app
