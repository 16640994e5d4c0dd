#pragma once
// PD control with joint-torque-sensor feedback, decentralized (jtf_model.hpp):
//   u = tau_s/gamma + B^-1 (ddq_d - kd de - kp e),      e = q - q_d      (MOTOR side, N m)
// The torque sensor cancels the load the link puts on the motor, so each joint behaves like
// the double integrator q_dd = a + (friction, coupling, disturbance) and the PD gains set a
// closed-loop bandwidth directly: kp = omega^2, kd = 2 zeta omega. Defaults: omega = 30 rad/s,
// zeta = 1 (critically damped), i.e. kp = 900 1/s^2, kd = 60 1/s.
// (Chosen over the plain u = tau_s/gamma - (kp e + kd de)/gamma because that form's bandwidth
// depends on the unknown link inertia and its gains would have to change with gamma and I_m.)
#include <array>

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"

namespace mrm {

struct PdJtfGains {
  double kp = 900.0;               // 1/s^2
  double kd = 60.0;                // 1/s
  double rotor_inertia = 3.45e-5;  // kg m^2 (default: the module's)
  double gear_ratio = 101.0;       // (default: the module's)

  // Not in the paper: its preset `paper` is these defaults.
  static PdJtfGains paper() { return {}; }
  GainProblem validate() const;
  static const std::array<GainField<PdJtfGains>, 4>& fields();
};

// u = tau_s/gamma + B^-1 (ddq_d - kd de - kp e).
class PdJtfJointController final : public JointController {
 public:
  explicit PdJtfJointController(const PdJtfGains& gains);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;

 private:
  PdJtfGains gains_;
  double B_;
};

}  // namespace mrm
