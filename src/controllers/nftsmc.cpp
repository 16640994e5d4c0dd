#include "mrm/controllers/nftsmc.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"
#include "mrm/controllers/command.hpp"
#include "mrm/controllers/jtf_model.hpp"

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

GainProblem NftsmcGains::validate() const {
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

double nftsmc_surface(const NftsmcGains& g, double e, double de) noexcept {
  return e + sig(e, g.lambda) / g.alpha + sig(de, g.p / g.q) / g.beta;
}

double nftsmc_error_acceleration(const NftsmcGains& g, double e, double de, double sw_s) noexcept {
  const double r = g.p / g.q;
  // Only nonnegative powers: 2 - r > 0 and lambda - 1 >= 0, so de = 0 or e = 0 give finite values
  // (std::pow(0, 0) = 1 covers lambda = 1).
  const double e_weight = 1.0 + (g.lambda / g.alpha) * std::pow(std::abs(e), g.lambda - 1.0);
  return -(g.beta / r) * sig(de, 2.0 - r) * e_weight - g.k * sw_s;
}

NftsmcLaw::NftsmcLaw(const NftsmcGains& g) noexcept
    : r_(g.p / g.q),
      inv_alpha_(1.0 / g.alpha),
      inv_beta_(1.0 / g.beta),
      minus_beta_over_r_(-(g.beta / r_)),
      lambda_over_alpha_(g.lambda / g.alpha),
      k_(g.k),
      e_power_(g.lambda - 1.0),
      r_power_(r_),
      two_minus_r_(2.0 - r_) {}

NftsmcLaw::Terms NftsmcLaw::evaluate(double e, double de) const noexcept {
  const double ae = std::abs(e);
  const double e_pow = e_power_.abs_pow(ae);  // |e|^(lambda-1); lambda >= 1 (pow(0, 0) = 1)
  const double sig_lambda_e = std::copysign(ae * e_pow, e);
  const double ad = std::abs(de);
  double pow_r = 0.0, pow_2_minus_r = 0.0;  // |de|^(p/q), |de|^(2-p/q)
  // p/q = num/den with 1 < p/q < 2, so 2 - p/q = (2 den - num)/den.
  const int num = r_power_.numerator(), den = r_power_.denominator();
  if (den == 3 && num == 5) {  // the paper's 5/3
    const double root = fast_cbrt(ad);
    pow_r = ad * (root * root);
    pow_2_minus_r = root;
  } else if (den == 3 && num == 4) {
    const double root = fast_cbrt(ad);
    pow_r = ad * root;
    pow_2_minus_r = root * root;
  } else if (den == 2) {  // 3/2
    const double root = std::sqrt(ad);
    pow_r = ad * root;
    pow_2_minus_r = root;
  } else {
    pow_2_minus_r = std::pow(ad, two_minus_r_);
    pow_r = ad > 0.0 && ad < std::numeric_limits<double>::infinity() ? ad * (ad / pow_2_minus_r) : std::pow(ad, r_);
  }
  Terms t;
  t.s = e + sig_lambda_e * inv_alpha_ + std::copysign(pow_r, de) * inv_beta_;
  t.equivalent = minus_beta_over_r_ * std::copysign(pow_2_minus_r, de) * (1.0 + lambda_over_alpha_ * e_pow);
  return t;
}

NftsmcJointController::NftsmcJointController(const NftsmcGains& gains, Switching switching)
    : gains_(gains),
      law_(gains),
      B_(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio)),
      switching_{switching, gains.boundary_layer} {
  if (const GainProblem p = gains.validate()) throw std::invalid_argument("nftsmc: gain " + p.gain + ": " + p.expected);
}

void NftsmcJointController::reset(const JointSignals& initial) noexcept {
  s_ = law_.evaluate(initial.q - initial.q_ref, initial.dq - initial.dq_ref).s;
}

ControlStatus NftsmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const double e = in.q - in.q_ref;
  const double de = in.dq - in.dq_ref;
  const NftsmcLaw::Terms terms = law_.evaluate(e, de);
  s_ = terms.s;
  const double a = in.ddq_ref + law_.error_acceleration(terms, switching_(s_));
  const double command = jtf_command(B_, in.tau_s, gains_.gear_ratio, a);
  if (!accept_command(command, u)) return ControlStatus::non_finite;
  return ControlStatus::ok;
}

}  // namespace mrm
