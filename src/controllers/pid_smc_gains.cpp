// PidSmcGains: its fields, the paper's values and the check of a set of gains. Compiled for the
// host and for the firmware (no allocation, no exceptions here).
#include <cmath>

#include "mrm/controllers/pid_smc.hpp"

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

GainCheck PidSmcGains::check() const noexcept {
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

}  // namespace mrm
