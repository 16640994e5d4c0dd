#include "mrm/controllers/pid_smc.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"
#include "mrm/controllers/command.hpp"
#include "mrm/controllers/jtf_model.hpp"

namespace mrm {

const std::array<GainField<PidSmcGains>, 7>& PidSmcGains::fields() {
  using G = PidSmcGains;
  static const std::array<GainField<G>, 7> f = {{
      {"kp", &G::kp, "1/s"},
      {"ki", &G::ki, "1/s^2"},
      {"kd", &G::kd, ""},
      {"k_switch", &G::k_switch, "rad/s^2"},
      {"boundary_layer", &G::boundary_layer, "rad/s"},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
  }};
  return f;
}

PidSmcGains PidSmcGains::paper() {
  PidSmcGains g;
  g.kp = 230.0;
  g.ki = 98.0;
  g.kd = 10.0;
  g.k_switch = 20.0;  // rad/s^2 at the joint: the paper's unit-less k = 20 read literally
  g.boundary_layer = 0.05;
  return g;
}

GainProblem PidSmcGains::validate() const {
  auto bad = [](double x, bool allow_zero) { return !std::isfinite(x) || (allow_zero ? x < 0.0 : x <= 0.0); };
  if (bad(kp, true)) return {"kp", "a finite number >= 0", ""};
  if (bad(ki, true)) return {"ki", "a finite number >= 0", ""};
  if (bad(kd, false)) return {"kd", "a finite number > 0 (the law divides by kd)", ""};
  if (bad(k_switch, true)) return {"k_switch", "a finite number >= 0", ""};
  if (bad(boundary_layer, false)) return {"boundary_layer", "a finite number > 0", ""};
  if (bad(rotor_inertia, false)) return {"rotor_inertia", "a finite number > 0", ""};
  if (bad(gear_ratio, false)) return {"gear_ratio", "a finite number > 0", ""};
  return {};
}

PidSmcJointController::PidSmcJointController(const PidSmcGains& gains, Switching switching)
    : gains_(gains),
      B_(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio)),
      switching_{switching, gains.boundary_layer} {
  if (const GainProblem p = gains.validate())
    throw std::invalid_argument("pid_smc: gain " + p.gain + ": " + p.expected);
}

void PidSmcJointController::reset(const JointSignals& initial) noexcept {
  integral_e_ = 0.0;
  s_ = gains_.kp * (initial.q - initial.q_ref) + gains_.kd * (initial.dq - initial.dq_ref);
}

ControlStatus PidSmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const PidSmcGains& g = gains_;
  const double e = in.q - in.q_ref;
  const double de = in.dq - in.dq_ref;
  s_ = g.kp * e + g.ki * integral_e_ + g.kd * de;
  const double a = in.ddq_ref - (g.kp * de + g.ki * e) / g.kd - g.k_switch * switching_(s_);
  const double command = jtf_command(B_, in.tau_s, g.gear_ratio, a);
  if (!accept_command(command, u)) return ControlStatus::non_finite;
  integral_e_ += dt * e;
  return ControlStatus::ok;
}

const char* PidSmcJointController::diagnostic_name(int k) const noexcept {
  return k == 0 ? "s" : (k == 1 ? "integral_e" : "");
}

double PidSmcJointController::diagnostic(int k) const noexcept { return k == 0 ? s_ : (k == 1 ? integral_e_ : 0.0); }

}  // namespace mrm
