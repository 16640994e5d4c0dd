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
//
// The law is PidSmcJoint<Scalar> (double on the host, float on a Cortex-M4F; init() returns a
// status); PidSmcJointController is the host's JointController around the double one.
#include <array>
#include <cmath>

#include "mrm/controllers/command.hpp"
#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/jtf_model.hpp"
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
  GainCheck check() const noexcept;  // allocates nothing (the firmware path)
  GainProblem validate() const { return to_problem(check()); }
  static const std::array<GainField<PidSmcGains>, 7>& fields();
};

// u = tau_s/gamma + B^-1 (ddq_d - (kp de + ki e)/kd - k_switch sw(s)),  s = kp e + ki int(e) + kd de,
// in Scalar arithmetic. gains.k_switch in rad/s^2 at the joint (the factory converts a
// motor-side k_switch).
template <class Scalar>
class PidSmcJoint {
 public:
  using Signals = BasicJointSignals<Scalar>;
  PidSmcJoint() noexcept = default;  // not ready until init() succeeded
  GainCheck init(const PidSmcGains& gains, Switching switching) noexcept {
    if (const GainCheck c = gains.check()) return c;
    if (const GainCheck c = gains_in_precision<Scalar>(gains)) return c;
    const auto S = [](double x) { return static_cast<Scalar>(x); };
    const Scalar B = S(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio));  // in double, rounded once
    if (!(std::isfinite(B) && B > Scalar(0)))
      return {"rotor_inertia", "rotor_inertia x gear_ratio whose inverse the law's precision can represent",
              "gear_ratio"};
    g_ = {S(gains.kp), S(gains.ki), S(gains.kd), S(gains.k_switch), S(gains.gear_ratio)};
    B_ = B;
    switching_ = {switching, S(gains.boundary_layer)};
    return {};
  }
  void reset(const Signals& initial) noexcept {
    integral_e_ = Scalar(0);
    s_ = g_.kp * (initial.q - initial.q_ref) + g_.kd * (initial.dq - initial.dq_ref);
  }
  ControlStatus update(const Signals& in, Scalar dt, Scalar& u) noexcept {
    if (!(std::isfinite(dt) && dt > Scalar(0))) return ControlStatus::invalid_period;
    const Params& g = g_;
    const Scalar e = in.q - in.q_ref;
    const Scalar de = in.dq - in.dq_ref;
    s_ = g.kp * e + g.ki * integral_e_ + g.kd * de;
    const Scalar a = in.ddq_ref - (g.kp * de + g.ki * e) / g.kd - g.k_switch * switching_(s_);
    const Scalar command = jtf_command(B_, in.tau_s, g.gear_ratio, a);
    if (!accept_command(command, u)) return ControlStatus::non_finite;
    integral_e_ += dt * e;
    return ControlStatus::ok;
  }
  static constexpr int diagnostic_count() noexcept { return 2; }
  static const char* diagnostic_name(int k) noexcept { return k == 0 ? "s" : (k == 1 ? "integral_e" : ""); }
  Scalar diagnostic(int k) const noexcept { return k == 0 ? s_ : (k == 1 ? integral_e_ : Scalar(0)); }

 private:
  struct Params {
    Scalar kp, ki, kd, k_switch, gear_ratio;
  };
  Params g_{};
  Scalar B_ = Scalar(0);
  BasicSwitchingFunction<Scalar> switching_;
  Scalar integral_e_ = Scalar(0);  // rad s
  Scalar s_ = Scalar(0);
};

// The host's pid_smc JointController: PidSmcJoint<double>.
class PidSmcJointController final : public JointController {
 public:
  // gains.k_switch in rad/s^2 at the joint (the factory converts a motor-side k_switch).
  // Throws std::invalid_argument if gains.validate() fails.
  PidSmcJointController(const PidSmcGains& gains, Switching switching);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override { return PidSmcJoint<double>::diagnostic_count(); }
  const char* diagnostic_name(int k) const noexcept override { return PidSmcJoint<double>::diagnostic_name(k); }
  double diagnostic(int k) const noexcept override { return joint_.diagnostic(k); }

 private:
  PidSmcJoint<double> joint_;
};

}  // namespace mrm
