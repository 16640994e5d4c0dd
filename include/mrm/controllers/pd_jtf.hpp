#pragma once
// PD control with joint-torque-sensor feedback, decentralized (jtf_model.hpp):
//   u = tau_s/gamma + B^-1 (ddq_d - kd de - kp e),      e = q - q_d      (MOTOR side, N m)
// The torque sensor cancels the load the link puts on the motor, so each joint behaves like
// the double integrator q_dd = a + (friction, coupling, disturbance) and the PD gains set a
// closed-loop bandwidth directly: kp = omega^2, kd = 2 zeta omega. Defaults: omega = 30 rad/s,
// zeta = 1 (critically damped), i.e. kp = 900 1/s^2, kd = 60 1/s.
// (Chosen over the plain u = tau_s/gamma - (kp e + kd de)/gamma because that form's bandwidth
// depends on the unknown link inertia and its gains would have to change with gamma and I_m.)
//
// The law is PdJtfJoint<Scalar> (double on the host, float on a Cortex-M4F; init() returns a
// status); PdJtfJointController is the host's JointController around the double one.
#include <array>
#include <cmath>

#include "mrm/controllers/command.hpp"
#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/jtf_model.hpp"

namespace mrm {

struct PdJtfGains {
  double kp = 900.0;               // 1/s^2
  double kd = 60.0;                // 1/s
  double rotor_inertia = 3.45e-5;  // kg m^2 (default: the module's)
  double gear_ratio = 101.0;       // (default: the module's)

  // Not in the paper: its preset `paper` is these defaults.
  static PdJtfGains paper() { return {}; }
  GainCheck check() const noexcept;  // allocates nothing (the firmware path)
  GainProblem validate() const { return to_problem(check()); }
  static const std::array<GainField<PdJtfGains>, 4>& fields();
};

// u = tau_s/gamma + B^-1 (ddq_d - kd de - kp e), in Scalar arithmetic.
template <class Scalar>
class PdJtfJoint {
 public:
  using Signals = BasicJointSignals<Scalar>;
  PdJtfJoint() noexcept = default;  // not ready until init() succeeded
  GainCheck init(const PdJtfGains& gains) noexcept {
    if (const GainCheck c = gains.check()) return c;
    if (const GainCheck c = gains_in_precision<Scalar>(gains)) return c;
    const Scalar B = static_cast<Scalar>(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio));
    if (!(std::isfinite(B) && B > Scalar(0)))
      return {"rotor_inertia", "rotor_inertia x gear_ratio whose inverse the law's precision can represent",
              "gear_ratio"};
    kp_ = static_cast<Scalar>(gains.kp);
    kd_ = static_cast<Scalar>(gains.kd);
    gear_ratio_ = static_cast<Scalar>(gains.gear_ratio);
    B_ = B;
    return {};
  }
  void reset(const Signals& /*initial*/) noexcept {}
  ControlStatus update(const Signals& in, Scalar dt, Scalar& u) noexcept {
    if (!(std::isfinite(dt) && dt > Scalar(0))) return ControlStatus::invalid_period;
    const Scalar a = in.ddq_ref - kd_ * (in.dq - in.dq_ref) - kp_ * (in.q - in.q_ref);
    const Scalar command = jtf_command(B_, in.tau_s, gear_ratio_, a);
    if (!accept_command(command, u)) return ControlStatus::non_finite;
    return ControlStatus::ok;
  }
  static constexpr int diagnostic_count() noexcept { return 0; }

 private:
  Scalar kp_ = Scalar(0), kd_ = Scalar(0), gear_ratio_ = Scalar(0), B_ = Scalar(0);
};

// The host's pd_jtf JointController: PdJtfJoint<double>.
class PdJtfJointController final : public JointController {
 public:
  // Throws std::invalid_argument if gains.validate() fails.
  explicit PdJtfJointController(const PdJtfGains& gains);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;

 private:
  PdJtfJoint<double> joint_;
};

}  // namespace mrm
