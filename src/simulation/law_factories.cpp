// The factories of the decentralized laws (nn_itsmc, pid_smc, nftsmc, pd_jtf): each reads its
// gains and options from a ControllerSpec (make_decentralized) and builds one JointController
// per module. Registered in controller_factory.cpp.
#include <memory>

#include "decentralized_factory.hpp"
#include "law_factories.hpp"
#include "mrm/controllers/jtf_model.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_nn_itsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  auto read_options = [](GainReader& reader) {
    NnItsmcOptions options;
    options.observer = reader.read_bool("observer", true);
    options.f_network = reader.read_bool("f_network", true);
    options.p_network = reader.read_bool("p_network", true);
    options.compensator = reader.read_bool("compensator", true);
    options.super_twisting = reader.read_bool("super_twisting", true);
    options.eps_adaptation = reader.read_bool("eps_adaptation", true);
    options.switching = read_switching(reader);
    options.loop_resolution = reader.read_word("loop_resolution", {"manifold", "full"}, "manifold") == "manifold"
                                  ? LoopResolution::manifold
                                  : LoopResolution::full;
    return options;
  };
  return make_decentralized<NnItsmcGains>(
      spec, ctx, "nn_itsmc", read_options,
      [](const NnItsmcGains& g, const NnItsmcOptions& o) { return std::make_unique<NnItsmcJointController>(g, o); });
}

std::unique_ptr<ArmController> make_pid_smc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized<PidSmcGains>(
      spec, ctx, "pid_smc", read_sliding_mode_options, [](PidSmcGains g, const SlidingModeOptions& o) {
        g.k_switch = o.joint_acceleration(g.k_switch, jtf_input_gain(g.rotor_inertia, g.gear_ratio));
        return std::make_unique<PidSmcJointController>(g, o.switching);
      });
}

std::unique_ptr<ArmController> make_nftsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized<NftsmcGains>(
      spec, ctx, "nftsmc", read_sliding_mode_options, [](NftsmcGains g, const SlidingModeOptions& o) {
        g.k = o.joint_acceleration(g.k, jtf_input_gain(g.rotor_inertia, g.gear_ratio));
        return std::make_unique<NftsmcJointController>(g, o.switching);
      });
}

std::unique_ptr<ArmController> make_pd_jtf_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  struct NoOptions {};
  return make_decentralized<PdJtfGains>(
      spec, ctx, "pd_jtf", [](GainReader&) { return NoOptions{}; },
      [](const PdJtfGains& g, NoOptions) { return std::make_unique<PdJtfJointController>(g); });
}

}  // namespace mrm
