#include "mrm/controllers/factory.hpp"

#include "mrm/controllers/computed_torque.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/open_loop.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/io/input_error.hpp"

namespace mrm {

std::vector<std::string> controller_types() {
  return {"open_loop", "nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "computed_torque"};
}

std::unique_ptr<ArmController> make_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  if (ctx.model.dof() <= 0) throw InputError(spec.where, "a controller needs a robot with at least one joint");
  if (spec.type == "open_loop") return make_open_loop_controller(spec, ctx);
  if (spec.type == "nn_itsmc") return make_nn_itsmc_controller(spec, ctx);
  if (spec.type == "pid_smc") return make_pid_smc_controller(spec, ctx);
  if (spec.type == "nftsmc") return make_nftsmc_controller(spec, ctx);
  if (spec.type == "pd_jtf") return make_pd_jtf_controller(spec, ctx);
  if (spec.type == "computed_torque") return make_computed_torque_controller(spec, ctx);
  std::string list;
  for (const auto& t : controller_types()) list += (list.empty() ? "" : ", ") + t;
  throw InputError(spec.where, "a controller type: one of " + list + " (got \"" + spec.type + "\")");
}

}  // namespace mrm
