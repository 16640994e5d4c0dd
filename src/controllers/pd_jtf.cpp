// The host's pd_jtf JointController: PdJtfJoint<double> (pd_jtf.hpp) behind the virtual interface.
#include "mrm/controllers/pd_jtf.hpp"

#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"

namespace mrm {

PdJtfJointController::PdJtfJointController(const PdJtfGains& gains) {
  if (const GainProblem p = gains.validate()) throw std::invalid_argument("pd_jtf: gain " + p.gain + ": " + p.expected);
  if (const GainCheck c = joint_.init(gains))
    throw std::invalid_argument(std::string("pd_jtf: gain ") + c.gain + ": " + c.expected);
}

void PdJtfJointController::reset(const JointSignals& initial) noexcept { joint_.reset(initial); }

ControlStatus PdJtfJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  return joint_.update(in, dt, u);
}

}  // namespace mrm
