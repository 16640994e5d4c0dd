// NnItsmcGains (its fields, the paper's values, the check of a set of gains) and the double
// instantiation of the law, NnItsmcJoint<double>. Compiled for the host and for the firmware (no
// allocation, no exceptions here).
#include <cmath>
#include <limits>

#include "mrm/controllers/nn_itsmc.hpp"

namespace mrm {

template class NnItsmcJoint<double>;

namespace {

bool positive_finite(double x) noexcept { return x > 0.0 && std::isfinite(x); }
bool non_negative_finite(double x) noexcept { return x >= 0.0 && std::isfinite(x); }

}  // namespace

const std::array<GainField<NnItsmcGains>, 26>& NnItsmcGains::fields() {
  using G = NnItsmcGains;
  static const std::array<GainField<G>, 26> f = {{
      {"lambda", &G::lambda, "1/s"},
      {"mu", &G::mu, ""},
      {"nu", &G::nu, ""},
      {"alpha1", &G::alpha1, ""},
      {"alpha2", &G::alpha2, ""},
      {"sigma", &G::sigma, "1/s"},
      {"k1", &G::k1, ""},
      {"k2", &G::k2, ""},
      {"rbf_width", &G::rbf_width, ""},
      {"rbf_centre_min", &G::rbf_centre_min, ""},
      {"rbf_centre_max", &G::rbf_centre_max, ""},
      {"p_width", &G::p_width, "rad/s"},
      {"p_centre_min", &G::p_centre_min, "rad/s"},
      {"p_centre_max", &G::p_centre_max, "rad/s"},
      {"xi_f", &G::xi_f, ""},
      {"xi_p", &G::xi_p, ""},
      {"xi_gamma", &G::xi_gamma, ""},
      {"psi", &G::psi, ""},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
      {"leakage", &G::leakage, "1/s"},
      {"w_f_max", &G::w_f_max, "rad/s^2"},
      {"w_p_max", &G::w_p_max, "rad/s^2"},
      {"w_gamma_max", &G::w_gamma_max, "N m"},
      {"eps_max", &G::eps_max, "rad/s^2"},
      {"boundary_layer", &G::boundary_layer, "rad/s"},
  }};
  return f;
}

NnItsmcGains NnItsmcGains::paper() {
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  NnItsmcGains g;
  g.alpha1 = 3.0;
  g.p_width = 3.0;  // the one layout of all three networks: centres [-2 -1 0 1 2], width 3
  g.p_centre_min = -2.0;
  g.p_centre_max = 2.0;
  g.xi_f = 0.003;
  g.xi_p = 500.0;
  g.leakage = 0.0;
  g.w_f_max = g.w_p_max = g.w_gamma_max = g.eps_max = kNoBound;
  return g;
}

GainCheck NnItsmcGains::check() const noexcept {
  struct Named {
    const char* name;
    double value;
  };
  const Named positives[] = {{"lambda", lambda},
                             {"mu", mu},
                             {"nu", nu},
                             {"sigma", sigma},
                             {"k1", k1},
                             {"k2", k2},
                             {"rbf_width", rbf_width},
                             {"p_width", p_width},
                             {"rotor_inertia", rotor_inertia},
                             {"gear_ratio", gear_ratio},
                             {"boundary_layer", boundary_layer}};
  for (const auto& p : positives)
    if (!positive_finite(p.value)) return {p.name, "a finite number > 0", ""};
  const Named rates[] = {{"xi_f", xi_f}, {"xi_p", xi_p}, {"xi_gamma", xi_gamma}, {"psi", psi}, {"leakage", leakage}};
  for (const auto& r : rates)
    if (!non_negative_finite(r.value)) return {r.name, "a finite number >= 0", ""};
  if (!(alpha2 > 1.0 && alpha2 < 2.0)) return {"alpha2", "1 < alpha2 < 2 (Eq. 9)", ""};
  if (!positive_finite(alpha1)) return {"alpha1", "a finite number > 0", ""};
  if (!std::isfinite(rbf_centre_min)) return {"rbf_centre_min", "a finite number", ""};
  if (!(rbf_centre_max > rbf_centre_min) || !std::isfinite(rbf_centre_max))
    return {"rbf_centre_max", "a finite number > rbf_centre_min", "rbf_centre_min"};
  if (!std::isfinite(p_centre_min)) return {"p_centre_min", "a finite number", ""};
  if (!(p_centre_max > p_centre_min) || !std::isfinite(p_centre_max))
    return {"p_centre_max", "a finite number > p_centre_min", "p_centre_min"};
  const Named bounds[] = {
      {"w_f_max", w_f_max}, {"w_p_max", w_p_max}, {"w_gamma_max", w_gamma_max}, {"eps_max", eps_max}};
  for (const auto& b : bounds)  // +inf (no projection) passes
    if (!(b.value > 0.0)) return {b.name, "a number > 0 (for no bound: preset paper, and leave the gain out)", ""};
  return {};
}

}  // namespace mrm
