#pragma once
// PID sliding-mode control (baseline "PID-SMC" of the paper), decentralized, on the JTF nominal
// model (jtf_model.hpp).
//
// Sliding surface with PID structure (Eker, "Sliding mode control with PID sliding surface and
// experimental application to an electromechanical plant", ISA Transactions 45(1), 2006):
//   s = kp e + ki int(e) + kd de,                    e = q - q_d
// Equivalent control (s_dot = 0 on the nominal model) plus a switching term:
//   a = ddq_d - (kp de + ki e)/kd - k_switch sw(s),  u = tau_s/gamma + B^-1 a   (MOTOR side, N m)
// so that s_dot = -kd k_switch sw(s) + kd (model error). sw = sgn (default) or sat(s/phi).
// int(e) advances by explicit Euler after the command is computed.
#include <array>

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/sliding_math.hpp"

namespace mrm {

struct PidSmcGains {
  double kp = 230.0;               // 1/s (paper)
  double ki = 98.0;                // 1/s^2 (paper)
  double kd = 10.0;                // dimensionless (paper)
  double k_switch = 117.0;         // rad/s^2, switching gain (not in the paper): 1.2 x the bound of
                                   // what it must reject on the shipped arms under the paper's
                                   // disturbance (97.5 rad/s^2; switching_bound.hpp, docs/controllers.md)
  double boundary_layer = 0.05;    // unit of s (rad/s); only with switching: saturation
  double rotor_inertia = 3.45e-5;  // kg m^2 (default: the module's)
  double gear_ratio = 101.0;       // (default: the module's)

  // The paper's values (kp, ki, kd) and, for what the paper leaves out, the values this library
  // shipped before its defaults were engineered (k_switch = NFTSMC's k = 20 read as rad/s^2).
  static PidSmcGains paper();
  GainProblem validate() const;
  static const std::array<GainField<PidSmcGains>, 7>& fields();
};

// u = tau_s/gamma + B^-1 (ddq_d - (kp de + ki e)/kd - k_switch sw(s)),  s = kp e + ki int(e) + kd de.
class PidSmcJointController final : public JointController {
 public:
  // gains.k_switch in rad/s^2 at the joint (the factory converts a motor-side k_switch).
  PidSmcJointController(const PidSmcGains& gains, Switching switching);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override { return 2; }
  const char* diagnostic_name(int k) const noexcept override;
  double diagnostic(int k) const noexcept override;

 private:
  PidSmcGains gains_;
  double B_;
  SwitchingFunction switching_;
  double integral_e_ = 0.0;  // rad s
  double s_ = 0.0;
};

}  // namespace mrm
