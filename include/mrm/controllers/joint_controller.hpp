#pragma once
// The joint controller interface: what one module's controller sees and does.
//
// Decentralization is enforced by types: a JointController is handed a JointSignals, which holds
// only what module i's own electronics can measure or know: its own joint position and velocity,
// its own torque-sensor reading, its reference, its own clock and the command it issued last.
// It never sees the applied torque, the true saturation limits, the fault state, the
// disturbance or another joint's signals. DecentralizedController runs one JointController per
// module and is the only code that slices the arm's signals.
//
// Real-time contract: after construction, reset() and update() allocate nothing, throw nothing,
// lock nothing and print nothing.
//
// ControlStatus values are the C interface's (joint_controller.h: MRM_JC_OK, ...): keep them equal.

namespace mrm {

enum class ControlStatus {
  ok = 0,
  invalid_period,  // dt not finite or <= 0: the command is left unchanged
  non_finite,      // the law produced NaN/inf (reported, command set to 0)
  failed,          // no command could be computed (e.g. a remote processor stopped answering,
                   // src/pil/): the command is left unchanged and the run must stop
};

const char* to_string(ControlStatus s) noexcept;

// What one joint module's controller may see at a control instant, in the Scalar of its
// arithmetic (double on the host; float on a Cortex-M4F's firmware, docs/embedded.md).
template <class Scalar>
struct BasicJointSignals {
  Scalar t = Scalar(0);        // s, the module's own clock
  Scalar q = Scalar(0);        // rad, own encoder
  Scalar dq = Scalar(0);       // rad/s, own velocity estimate
  Scalar tau_s = Scalar(0);    // N m, JOINT side: own torque sensor (reducer output to link)
  Scalar q_ref = Scalar(0);    // rad
  Scalar dq_ref = Scalar(0);   // rad/s
  Scalar ddq_ref = Scalar(0);  // rad/s^2
  Scalar u_prev = Scalar(0);   // N m, MOTOR side: the command this controller issued last period
};
using JointSignals = BasicJointSignals<double>;

// The host's interface to one module's controller (double). The laws themselves are templates on
// their scalar without virtual functions (e.g. NnItsmcJoint<Scalar>, nn_itsmc.hpp), which is what
// a module's firmware runs; each law's JointController holds its double instance.
class JointController {
 public:
  virtual ~JointController() = default;
  // Called once before the first update with the signals at t = 0 (u_prev = 0).
  virtual void reset(const JointSignals& initial) noexcept = 0;
  // One control period. dt (s) is the time since the previous update (the control period);
  // must be finite and > 0, else returns invalid_period and leaves u untouched.
  // u: MOTOR-side torque command, N m.
  virtual ControlStatus update(const JointSignals& in, double dt, double& u) noexcept = 0;
  // Optional internal signals (e.g. the sliding variable s), written beside the trajectory.
  virtual int diagnostic_count() const noexcept { return 0; }
  virtual const char* diagnostic_name(int /*k*/) const noexcept { return ""; }
  virtual double diagnostic(int /*k*/) const noexcept { return 0.0; }
};

}  // namespace mrm
