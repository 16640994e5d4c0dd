#pragma once
// The shape every decentralized controller's factory shares: per-joint gains start from the
// spec's preset (the defaults, or the paper's values) with each module's own motor (rotor inertia, gear ratio), the
// scenario's `controller.gains` override them, the controller reads its options, unknown names are rejected, every
// joint's gains are validated (InputError at the overriding entry), and one JointController is built per module. The
// firmware's configs (firmware_config.hpp) are read by the same function, read_decentralized().
#include <memory>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/controllers/sliding_math.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/gain_reader.hpp"

namespace mrm {

// One law's per-joint gains and its options, as the factory reads and checks them.
template <class Gains, class Options>
struct LawSetup {
  std::vector<Gains> gains;  // one per joint
  Options options;
};

// read_options(GainReader&) -> Options; finish(Gains&, const Options&) -> GainCheck runs on each
// joint's gains after validate(): it may convert a gain (a switching gain's unit) and report a
// problem (the firmware's precision), which becomes an InputError at the gain's entry.
template <class Gains, class ReadOptions, class Finish>
auto read_decentralized(const ControllerSpec& spec, const ControllerContext& ctx, const char* type,
                        ReadOptions read_options, Finish finish) {
  require_reference(spec, ctx.has_reference);
  const int n = ctx.model.dof();
  GainReader reader(spec, type, n, ctx.resolved);
  LawSetup<Gains, decltype(read_options(reader))> setup{preset_with_module_motor<Gains>(spec, ctx.model), {}};
  reader.apply(Gains::fields(), setup.gains);
  setup.options = read_options(reader);
  reader.reject_unknown();
  for (int i = 0; i < n; ++i)
    if (const GainProblem p = setup.gains[static_cast<std::size_t>(i)].validate()) reader.fail(p, i);
  for (int i = 0; i < n; ++i)
    if (const GainCheck c = finish(setup.gains[static_cast<std::size_t>(i)], setup.options))
      reader.fail(to_problem(c), i);
  return setup;
}

// One JointController per module from a setup: make_joint(const Gains&, const Options&) ->
// unique_ptr<JointController>.
template <class Setup, class MakeJoint>
std::unique_ptr<ArmController> make_decentralized(const Setup& setup, MakeJoint make_joint) {
  std::vector<std::unique_ptr<JointController>> joints;
  joints.reserve(setup.gains.size());
  for (const auto& g : setup.gains) joints.push_back(make_joint(g, setup.options));
  return std::make_unique<DecentralizedController>(std::move(joints));
}

// `controller.options.switching`: sign (the paper's Eq. 28, default) or saturation.
inline Switching read_switching(GainReader& reader) {
  return reader.read_word("switching", {"sign", "saturation"}, "sign") == "sign" ? Switching::sign
                                                                                 : Switching::saturation;
}

// The options of the two JTF sliding-mode baselines (pid_smc, nftsmc): `switching` as above, and
// `switching_gain_unit`, the unit of their switching gain k, which the paper leaves open
// (docs/controllers.md, "The switching gain's bound"):
//   joint_acceleration (default): k in rad/s^2 at the joint, used as it is;
//   motor_torque: k in N m on the motor side, i.e. k B = k / (I_m gamma) rad/s^2 through the
//   module's nominal motor.
struct SlidingModeOptions {
  Switching switching = Switching::sign;
  bool gain_is_motor_torque = false;
  // k in the law's unit (rad/s^2 at the joint), for nominal input gain B = 1/(I_m gamma).
  double joint_acceleration(double k, double B) const noexcept { return gain_is_motor_torque ? k * B : k; }
};

inline SlidingModeOptions read_sliding_mode_options(GainReader& reader) {
  SlidingModeOptions o;
  o.switching = read_switching(reader);
  o.gain_is_motor_torque = reader.read_word("switching_gain_unit", {"joint_acceleration", "motor_torque"},
                                            "joint_acceleration") == "motor_torque";
  return o;
}

}  // namespace mrm
