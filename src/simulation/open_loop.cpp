#include "mrm/simulation/open_loop.hpp"

#include <cmath>

#include "../realtime_violation.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm {

OpenLoopJoint::OpenLoopJoint(const std::string& torque_expression, const SourceLocation& where,
                             const std::vector<NamedConstant>& constants)
    : torque_(torque_expression, std::vector<std::string>{"t"}, where, constants) {}

ControlStatus OpenLoopJoint::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(dt > 0.0) || !std::isfinite(dt)) return ControlStatus::invalid_period;
  torque_.set(0, in.t);
  u = torque_.eval();
  if (!std::isfinite(u)) {
    u = 0.0;
    return ControlStatus::non_finite;
  }
  return ControlStatus::ok;
}

std::unique_ptr<ArmController> make_open_loop_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  const int n = ctx.model.dof();
  if (static_cast<int>(spec.torque.size()) != n) {
    SourceLocation where = spec.where;
    where.key = "controller.torque";
    throw InputError(where,
                     "a list of " + std::to_string(n) + " torque expressions of t (motor side, N m), one per joint");
  }
  for (const auto& g : spec.gains) throw InputError(g.where, "no gains: open_loop takes only controller.torque");
  for (const auto& o : spec.options) throw InputError(o.where, "no options: open_loop takes only controller.torque");
  if (ctx.resolved) *ctx.resolved = spec;  // its torque expressions are all there is
  std::vector<std::unique_ptr<JointController>> joints;
  for (int i = 0; i < n; ++i) {
    SourceLocation where = spec.where;
    where.key = "controller.torque[" + std::to_string(i) + "]";
    joints.push_back(std::make_unique<OpenLoopJoint>(spec.torque[static_cast<std::size_t>(i)], where, ctx.parameters));
  }
  return std::make_unique<DecentralizedController>(std::move(joints));
}

}  // namespace mrm
