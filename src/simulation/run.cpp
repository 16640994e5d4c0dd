#include "mrm/simulation/run.hpp"

#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_scenario_controller(const Scenario& scenario) {
  const ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                              scenario.parameters};
  return make_controller(scenario.controller, ctx);
}

namespace {
std::unique_ptr<Simulator> build(const Scenario& scenario) {
  return std::make_unique<Simulator>(scenario, make_scenario_controller(scenario));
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

}  // namespace mrm
