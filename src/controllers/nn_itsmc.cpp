// The host's nn_itsmc JointController: NnItsmcJoint<double> (nn_itsmc.hpp, instantiated in
// nn_itsmc_law.cpp) behind the virtual interface.
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"
#include "mrm/controllers/nn_itsmc.hpp"

namespace mrm {

NnItsmcJointController::NnItsmcJointController(const NnItsmcGains& gains, const NnItsmcOptions& options)
    : gains_(gains) {
  if (const GainProblem p = gains.validate())
    throw std::invalid_argument("nn_itsmc: gain " + p.gain + ": " + p.expected);
  if (const GainCheck c = joint_.init(gains, options))
    throw std::invalid_argument(std::string("nn_itsmc: gain ") + c.gain + ": " + c.expected);
}

void NnItsmcJointController::reset(const JointSignals& initial) noexcept { joint_.reset(initial); }

ControlStatus NnItsmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  return joint_.update(in, dt, u);
}

void NnItsmcJointController::update_lockstep(NnItsmcJointController* const* joints, NnItsmcJoint<double>** laws,
                                             const JointSignals* in, int n, double dt, double* u,
                                             ControlStatus* status) noexcept {
  for (int i = 0; i < n; ++i) {
    MRM_REALTIME_VIOLATION_FOR_TESTS();  // as in each update()
    laws[i] = &joints[i]->joint_;
  }
  NnItsmcJoint<double>::update_lockstep(laws, in, n, dt, u, status);
}

double NnItsmcJointController::diagnostic(int k) const noexcept { return joint_.diagnostic(k); }

}  // namespace mrm
