#include "mrm/controllers/pd_jtf.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"
#include "mrm/controllers/command.hpp"
#include "mrm/controllers/jtf_model.hpp"

namespace mrm {

const std::array<GainField<PdJtfGains>, 4>& PdJtfGains::fields() {
  using G = PdJtfGains;
  static const std::array<GainField<G>, 4> f = {{
      {"kp", &G::kp, "1/s^2"},
      {"kd", &G::kd, "1/s"},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
  }};
  return f;
}

GainProblem PdJtfGains::validate() const {
  if (!(std::isfinite(kp) && kp >= 0.0)) return {"kp", "a finite number >= 0", ""};
  if (!(std::isfinite(kd) && kd >= 0.0)) return {"kd", "a finite number >= 0", ""};
  if (!(std::isfinite(rotor_inertia) && rotor_inertia > 0.0)) return {"rotor_inertia", "a finite number > 0", ""};
  if (!(std::isfinite(gear_ratio) && gear_ratio > 0.0)) return {"gear_ratio", "a finite number > 0", ""};
  return {};
}

PdJtfJointController::PdJtfJointController(const PdJtfGains& gains)
    : gains_(gains), B_(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio)) {
  if (const GainProblem p = gains.validate()) throw std::invalid_argument("pd_jtf: gain " + p.gain + ": " + p.expected);
}

void PdJtfJointController::reset(const JointSignals& /*initial*/) noexcept {}

ControlStatus PdJtfJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const double a = in.ddq_ref - gains_.kd * (in.dq - in.dq_ref) - gains_.kp * (in.q - in.q_ref);
  const double command = jtf_command(B_, in.tau_s, gains_.gear_ratio, a);
  if (!accept_command(command, u)) return ControlStatus::non_finite;
  return ControlStatus::ok;
}

}  // namespace mrm
