#include "run_scenario.hpp"

#include <stdexcept>

#include "mrm/controllers/factory.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/output.hpp"

namespace mrm::app {

PreparedRun prepare_run(const std::string& scenario_path, const std::string& controller_override) {
  PreparedRun p;
  p.scenario = load_scenario_file(scenario_path);
  if (!controller_override.empty() && controller_override != p.scenario.controller.type) {
    ControllerSpec spec;
    spec.type = controller_override;
    spec.where = {"command line", 0, "--controller"};
    p.scenario.controller = spec;
  }
  const ControllerContext ctx{p.scenario.model, p.scenario.simulation.control_period, p.scenario.reference.given};
  auto controller = make_controller(p.scenario.controller, ctx);
  p.sim = std::make_unique<Simulator>(p.scenario, std::move(controller));
  return p;
}

RunSummary execute_run(PreparedRun& run, const std::string& out_dir) {
  OutputTransaction out(out_dir);
  RunSummary summary;
  {
    CsvTrajectoryWriter writer(out.temp_path("trajectory.csv"));
    summary = run.sim->run(&writer);
    if (!writer.ok()) throw std::runtime_error("could not write the trajectory in " + out_dir);
  }
  out.write_text("summary.json", summary_json_text(summary, *run.sim));
  out.commit();
  return summary;
}

}  // namespace mrm::app
