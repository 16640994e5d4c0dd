// PdJtfGains: its fields and the check of a set of gains. Compiled for the host and for the
// firmware (no allocation, no exceptions here).
#include <cmath>

#include "mrm/controllers/pd_jtf.hpp"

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

GainCheck PdJtfGains::check() const noexcept {
  if (!(std::isfinite(kp) && kp >= 0.0)) return {"kp", "a finite number >= 0", ""};
  if (!(std::isfinite(kd) && kd >= 0.0)) return {"kd", "a finite number >= 0", ""};
  if (!(std::isfinite(rotor_inertia) && rotor_inertia > 0.0)) return {"rotor_inertia", "a finite number > 0", ""};
  if (!(std::isfinite(gear_ratio) && gear_ratio > 0.0)) return {"gear_ratio", "a finite number > 0", ""};
  return {};
}

}  // namespace mrm
