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
  // When set, the factory writes here the controller as it resolved it: the type, the preset,
  // every gain with one value per joint (the preset's or default value, the module's motor, or
  // the scenario's) and every option with its value (given or default), in the order the
  // controller reads them. Built into a simulator instead of the spec, it runs the same
  // controller (the provenance block of every output records it; resolved_controller()).
  ControllerSpec* resolved = nullptr;
};

std::unique_ptr<ArmController> make_controller(const ControllerSpec& spec, const ControllerContext& ctx);

// The registered controller types, in the factory's order: exactly the types make_controller()
// accepts (one table in factory.cpp). For help texts, error messages, and the tests that must
// cover every controller.
std::vector<std::string> controller_types();

// The types a file may name: controller_types() and python (a Python class, which only the module
// mrm_ftc can bind: mrm/simulation/external_controller.hpp; elsewhere it is an InputError saying so).
std::vector<std::string> controller_types_in_files();

}  // namespace mrm
