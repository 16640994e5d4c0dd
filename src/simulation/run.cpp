#include "mrm/simulation/run.hpp"

#include "mrm/core/input_error.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_scenario_controller(const Scenario& scenario) {
  if (scenario.plant_engine && scenario.controller.type == "computed_torque")
    throw InputError(scenario.controller.where,
                     "a controller that needs no model of the links: computed_torque needs our model of them, and "
                     "with plant engine " +
                         scenario.plant_engine->name() + " the links are the engine's");
  const ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                              scenario.parameters};
  return make_controller(scenario.controller, ctx);
}

ControllerSpec resolved_controller(const Scenario& scenario) {
  ControllerSpec resolved;
  ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                        scenario.parameters};
  ctx.resolved = &resolved;
  make_controller(scenario.controller, ctx);
  return resolved;
}

namespace {
std::unique_ptr<Simulator> build(const Scenario& scenario, const ControllerWrap& wrap) {
  std::unique_ptr<ArmController> controller = make_scenario_controller(scenario);
  return std::make_unique<Simulator>(scenario, wrap ? wrap(std::move(controller)) : std::move(controller));
}
}  // namespace

std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const std::string& controller_type,
                                          const SourceLocation& where, const ControllerWrap& wrap) {
  if (controller_type.empty() || controller_type == scenario.controller.type) return build(scenario, wrap);
  Scenario other = scenario;
  other.controller = ControllerSpec{};
  other.controller.type = controller_type;
  other.controller.where = where;
  return build(other, wrap);
}

std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const ControllerSpec& controller) {
  Scenario other = scenario;
  other.controller = controller;
  return build(other, {});
}

}  // namespace mrm
