// The factories of the decentralized laws (nn_itsmc, pid_smc, nftsmc, pd_jtf): each reads its
// gains and options from a ControllerSpec (read_decentralized) and builds one JointController
// per module. Registered in controller_factory.cpp.
#include "law_factories.hpp"

#include <memory>

#include "mrm/controllers/jtf_model.hpp"

namespace mrm {

namespace {

// The law in the precision of `real_size` accepts the gains (4: float, 8: double; 0: no check).
template <template <class> class Law, class Gains, class... Options>
GainCheck accepted_in_precision(int real_size, const Gains& g, const Options&... o) {
  if (real_size == 4) return Law<float>().init(g, o...);
  if (real_size == 8) return Law<double>().init(g, o...);
  return {};
}

}  // namespace

LawSetup<NnItsmcGains, NnItsmcOptions> nn_itsmc_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                                      int real_size) {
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
  return read_decentralized<NnItsmcGains>(spec, ctx, "nn_itsmc", read_options,
                                          [real_size](const NnItsmcGains& g, const NnItsmcOptions& o) {
                                            return accepted_in_precision<NnItsmcJoint>(real_size, g, o);
                                          });
}

LawSetup<PidSmcGains, Switching> pid_smc_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                               int real_size) {
  auto setup = read_decentralized<PidSmcGains>(
      spec, ctx, "pid_smc", read_sliding_mode_options, [real_size](PidSmcGains& g, const SlidingModeOptions& o) {
        g.k_switch = o.joint_acceleration(g.k_switch, jtf_input_gain(g.rotor_inertia, g.gear_ratio));
        return accepted_in_precision<PidSmcJoint>(real_size, g, o.switching);
      });
  return {std::move(setup.gains), setup.options.switching};
}

LawSetup<NftsmcGains, Switching> nftsmc_setup(const ControllerSpec& spec, const ControllerContext& ctx, int real_size) {
  auto setup = read_decentralized<NftsmcGains>(
      spec, ctx, "nftsmc", read_sliding_mode_options, [real_size](NftsmcGains& g, const SlidingModeOptions& o) {
        g.k = o.joint_acceleration(g.k, jtf_input_gain(g.rotor_inertia, g.gear_ratio));
        return accepted_in_precision<NftsmcJoint>(real_size, g, o.switching);
      });
  return {std::move(setup.gains), setup.options.switching};
}

LawSetup<PdJtfGains, NoOptions> pd_jtf_setup(const ControllerSpec& spec, const ControllerContext& ctx, int real_size) {
  return read_decentralized<PdJtfGains>(
      spec, ctx, "pd_jtf", [](GainReader&) { return NoOptions{}; },
      [real_size](const PdJtfGains& g, NoOptions) { return accepted_in_precision<PdJtfJoint>(real_size, g); });
}

std::unique_ptr<ArmController> make_nn_itsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized(nn_itsmc_setup(spec, ctx), [](const NnItsmcGains& g, const NnItsmcOptions& o) {
    return std::make_unique<NnItsmcJointController>(g, o);
  });
}

std::unique_ptr<ArmController> make_pid_smc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized(pid_smc_setup(spec, ctx), [](const PidSmcGains& g, Switching s) {
    return std::make_unique<PidSmcJointController>(g, s);
  });
}

std::unique_ptr<ArmController> make_nftsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized(nftsmc_setup(spec, ctx), [](const NftsmcGains& g, Switching s) {
    return std::make_unique<NftsmcJointController>(g, s);
  });
}

std::unique_ptr<ArmController> make_pd_jtf_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  return make_decentralized(pd_jtf_setup(spec, ctx),
                            [](const PdJtfGains& g, NoOptions) { return std::make_unique<PdJtfJointController>(g); });
}

}  // namespace mrm
