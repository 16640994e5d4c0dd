#pragma once
// Builds the controller a scenario asks for. Throws InputError (with the file, line and key of
// the offending entry) for an unknown type, an unknown or invalid gain or option, or a list of
// the wrong length.
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/plant/expression.hpp"
#include "mrm/simulation/controller_spec.hpp"

namespace mrm {

struct ControllerContext {
  const Model& model;                          // rated limits, rotor inertia and gear ratio: each joint controller
                                               // copies its own module's nominal values (its configuration);
                                               // only centralized controllers keep the whole model.
  double control_period;                       // s
  bool has_reference;                          // whether the scenario gives a reference
  std::vector<NamedConstant> parameters = {};  // the scenario's parameters (open_loop's torque expressions)
};

std::unique_ptr<ArmController> make_controller(const ControllerSpec& spec, const ControllerContext& ctx);

// The registered controller types, in the factory's order: exactly the types make_controller()
// accepts (one table in factory.cpp). For help texts, error messages, and the tests that must
// cover every controller.
std::vector<std::string> controller_types();

}  // namespace mrm
