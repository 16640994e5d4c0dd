#include "mrm/run.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "mrm/controllers/factory.hpp"
#include "mrm/output.hpp"

namespace mrm {

namespace {
std::unique_ptr<Simulator> build(const Scenario& scenario) {
  const ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                              scenario.parameters};
  return std::make_unique<Simulator>(scenario, make_controller(scenario.controller, ctx));
}
}  // namespace

std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const std::string& controller_type,
                                          const SourceLocation& where) {
  if (controller_type.empty() || controller_type == scenario.controller.type) return build(scenario);
  ControllerSpec spec;
  spec.type = controller_type;
  spec.where = where;
  return make_simulator(scenario, spec);
}

std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const ControllerSpec& controller) {
  Scenario other = scenario;
  other.controller = controller;
  return build(other);
}

RunSummary write_run(Simulator& sim, OutputTransaction& out, const std::string& prefix) {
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
    summary = sim.run(writer.get());
    if (!writer->ok()) throw std::runtime_error("could not write " + out.dir() + "/" + trajectory);
  }
  out.write_text(prefix + "summary.json", summary_json_text(summary, sim));
  return summary;
}

}  // namespace mrm
