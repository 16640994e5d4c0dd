#pragma once
// The shape every decentralized controller's factory shares: per-joint gains start from the
// spec's preset (the defaults, or the paper's values) with each module's own motor (rotor inertia, gear ratio), the scenario's
// `controller.gains` override them, the controller reads its options, unknown names are
// rejected, every joint's gains are validated (InputError at the overriding entry), and one
// JointController is built per module.
#include <memory>
#include <vector>

#include "mrm/controller.hpp"
#include "mrm/controllers/factory.hpp"
#include "mrm/controllers/gain_reader.hpp"
#include "mrm/controllers/sliding_math.hpp"

namespace mrm {

// read_options(GainReader&) -> Options; make_joint(const Gains&, const Options&) -> unique_ptr<JointController>.
template <class Gains, class ReadOptions, class MakeJoint>
std::unique_ptr<ArmController> make_decentralized(const ControllerSpec& spec, const ControllerContext& ctx,
                                                  const char* type, ReadOptions read_options, MakeJoint make_joint) {
  require_reference(spec, ctx.has_reference);
  const int n = ctx.model.dof();
  GainReader reader(spec, type, n);
  std::vector<Gains> gains = preset_with_module_motor<Gains>(spec, ctx.model);
  reader.apply(Gains::fields(), gains);
  const auto options = read_options(reader);
  reader.reject_unknown();
  for (int i = 0; i < n; ++i)
    if (const GainProblem p = gains[static_cast<std::size_t>(i)].validate()) reader.fail(p, i);
  std::vector<std::unique_ptr<JointController>> joints;
  for (int i = 0; i < n; ++i) joints.push_back(make_joint(gains[static_cast<std::size_t>(i)], options));
  return std::make_unique<DecentralizedController>(std::move(joints));
}

// `controller.options.switching`: sign (the paper's Eq. 28, default) or saturation.
inline Switching read_switching(GainReader& reader) {
  return reader.read_word("switching", {"sign", "saturation"}, "sign") == "sign" ? Switching::sign
                                                                                 : Switching::saturation;
}

// A controller's last step: a finite command is issued; a non-finite one becomes 0 and false.
inline bool accept_command(double command, double& u) noexcept {
  const bool finite = std::isfinite(command);
  u = finite ? command : 0.0;
  return finite;
}

}  // namespace mrm
