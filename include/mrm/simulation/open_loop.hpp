#pragma once
// `open_loop`: each module applies a given motor-side torque u_i(t) (an expression of t), with
// no feedback. Decentralized: joint i's expression sees only its own clock.
#include <memory>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/plant/expression.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

class OpenLoopJoint final : public JointController {
 public:
  OpenLoopJoint(const std::string& torque_expression, const SourceLocation& where,
                const std::vector<NamedConstant>& constants = {});
  void reset(const JointSignals&) noexcept override {}
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;

 private:
  Expression torque_;  // motor side N m, variable t
};

// Builds the arm controller from controller.torque (one expression per joint).
std::unique_ptr<ArmController> make_open_loop_controller(const ControllerSpec& spec, const ControllerContext& ctx);

}  // namespace mrm
