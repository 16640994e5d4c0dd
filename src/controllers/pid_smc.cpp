// The host's pid_smc JointController: PidSmcJoint<double> (pid_smc.hpp) behind the virtual
// interface.
#include "mrm/controllers/pid_smc.hpp"

#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"

namespace mrm {

PidSmcJointController::PidSmcJointController(const PidSmcGains& gains, Switching switching) {
  if (const GainProblem p = gains.validate())
    throw std::invalid_argument("pid_smc: gain " + p.gain + ": " + p.expected);
  if (const GainCheck c = joint_.init(gains, switching))
    throw std::invalid_argument(std::string("pid_smc: gain ") + c.gain + ": " + c.expected);
}

void PidSmcJointController::reset(const JointSignals& initial) noexcept { joint_.reset(initial); }

ControlStatus PidSmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  return joint_.update(in, dt, u);
}

}  // namespace mrm
