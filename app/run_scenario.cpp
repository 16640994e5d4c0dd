#include "run_scenario.hpp"

#include <cerrno>
#include <cstring>
#include <memory>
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

RunSummary write_run(PreparedRun& run, OutputTransaction& out, const std::string& prefix) {
  const std::string trajectory = prefix + "trajectory.csv";
  RunSummary summary;
  {
    const std::string path = out.temp_path(trajectory);
    std::unique_ptr<CsvTrajectoryWriter> writer;
    try {
      writer = std::make_unique<CsvTrajectoryWriter>(path);
    } catch (const std::runtime_error&) {
      throw std::runtime_error("cannot write " + out.dir() + "/" + trajectory + ": " + std::strerror(errno));
    }
    summary = run.sim->run(writer.get());
    if (!writer->ok()) throw std::runtime_error("could not write " + out.dir() + "/" + trajectory);
  }
  out.write_text(prefix + "summary.json", summary_json_text(summary, *run.sim));
  return summary;
}

RunSummary execute_run(PreparedRun& run, const std::string& out_dir) {
  OutputTransaction out(out_dir);
  const RunSummary summary = write_run(run, out);
  out.commit();
  return summary;
}

}  // namespace mrm::app
