#include "mrm/simulation/controller_factory.hpp"

#include <fmt/format.h>

#include "law_factories.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"
#include "mrm/simulation/computed_torque.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "mrm/simulation/open_loop.hpp"
#include "mrm/simulation/plugin_controller.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_external_controller(const ControllerSpec& spec, const ControllerContext& ctx);

namespace {
using ControllerMaker = std::unique_ptr<ArmController> (*)(const ControllerSpec&, const ControllerContext&);
struct RegisteredController {
  const char* type;
  ControllerMaker make;
};
// The one list of controller types: make_controller() and controller_types() both read it.
constexpr RegisteredController kControllers[] = {
    {"open_loop", make_open_loop_controller}, {"nn_itsmc", make_nn_itsmc_controller},
    {"pid_smc", make_pid_smc_controller},     {"nftsmc", make_nftsmc_controller},
    {"pd_jtf", make_pd_jtf_controller},       {"computed_torque", make_computed_torque_controller},
    {"plugin", make_plugin_controller},
};
}  // namespace

std::vector<std::string> controller_types() {
  std::vector<std::string> types;
  for (const auto& c : kControllers) types.emplace_back(c.type);
  return types;
}

std::vector<std::string> controller_types_in_files() {
  std::vector<std::string> types = controller_types();
  types.emplace_back(kExternalControllerType);
  return types;
}

std::unique_ptr<ArmController> make_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  if (ctx.model.dof() <= 0) throw InputError(spec.where, "a controller needs a robot with at least one joint");
  // type: python is not in the table: it is built by the factory its spec carries (set from Python only).
  if (spec.type == kExternalControllerType) return make_external_controller(spec, ctx);
  for (const auto& c : kControllers)
    if (spec.type == c.type) return c.make(spec, ctx);
  throw InputError(spec.where, fmt::format("a controller type: one of {} (got \"{}\")",
                                           fmt::join(controller_types(), ", "), excerpt(spec.type)));
}

}  // namespace mrm
