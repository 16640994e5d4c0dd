// NftsmcGains: its fields, the paper's values and the check of a set of gains. Compiled for the
// host and for the firmware (no allocation, no exceptions here).
#include <cmath>

#include "mrm/controllers/nftsmc.hpp"

namespace mrm {

const std::array<GainField<NftsmcGains>, 9>& NftsmcGains::fields() {
  using G = NftsmcGains;
  static const std::array<GainField<G>, 9> f = {{
      {"beta", &G::beta, ""},
      {"p", &G::p, ""},
      {"q", &G::q, ""},
      {"lambda", &G::lambda, ""},
      {"alpha", &G::alpha, ""},
      {"k", &G::k, "rad/s^2"},
      {"boundary_layer", &G::boundary_layer, "rad"},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
  }};
  return f;
}

NftsmcGains NftsmcGains::paper() {
  NftsmcGains g;
  g.beta = 35.0;
  g.p = 5.0;
  g.q = 3.0;
  g.lambda = 7.0 / 5.0;
  g.alpha = 1.0;
  g.k = 20.0;  // rad/s^2 at the joint: the paper's unit-less k = 20 read literally
  g.boundary_layer = 1e-3;
  return g;
}

GainCheck NftsmcGains::check() const noexcept {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(beta)) return {"beta", "a finite number > 0", ""};
  if (!positive(p)) return {"p", "a finite number > 0", ""};
  if (!positive(q)) return {"q", "a finite number > 0", ""};
  // 1 < p/q < 2: the surface is terminal (p/q > 1 gives finite-time convergence on s = 0) and
  // the equivalent control has the nonnegative power 2 - p/q of de (nonsingular).
  if (!(p / q > 1.0 && p / q < 2.0)) return {"p", "1 < p/q < 2", "q"};
  if (!(std::isfinite(lambda) && lambda >= 1.0))
    return {"lambda", "a finite number >= 1 (|e|^(lambda-1) must not be singular at e = 0)", ""};
  if (!positive(alpha)) return {"alpha", "a finite number > 0", ""};
  if (!(std::isfinite(k) && k >= 0.0)) return {"k", "a finite number >= 0", ""};
  if (!positive(boundary_layer)) return {"boundary_layer", "a finite number > 0", ""};
  if (!positive(rotor_inertia)) return {"rotor_inertia", "a finite number > 0", ""};
  if (!positive(gear_ratio)) return {"gear_ratio", "a finite number > 0", ""};
  return {};
}

}  // namespace mrm
