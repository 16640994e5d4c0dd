#include "mrm/run.hpp"

#include "mrm/controllers/factory.hpp"

namespace mrm {

std::unique_ptr<Simulator> make_simulator(const Scenario& scenario, const std::string& controller_type) {
  if (!controller_type.empty() && controller_type != scenario.controller.type) {
    Scenario other = scenario;
    other.controller = ControllerSpec{};
    other.controller.type = controller_type;
    other.controller.where = {"command line", 0, "--controller"};
    return make_simulator(other);
  }
  const ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given,
                              scenario.parameters};
  return std::make_unique<Simulator>(scenario, make_controller(scenario.controller, ctx));
}

}  // namespace mrm
