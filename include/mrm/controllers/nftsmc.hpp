#pragma once
// Nonsingular fast terminal sliding-mode control (baseline "NFTSMC" of the paper),
// decentralized, on the JTF nominal model (jtf_model.hpp).
//
// Surface (Yang & Yang, "Nonsingular fast terminal sliding-mode control for nonlinear dynamical
// systems", Int. J. Robust Nonlinear Control 21(16), 2011; the e-free form is the nonsingular
// terminal surface of Feng, Yu & Man, Automatica 38(12), 2002):
//   s = e + (1/alpha) sig^lambda(e) + (1/beta) sig^(p/q)(de),      1 < p/q < 2, lambda >= 1
// Nonsingular equivalent control plus switching (no negative power of de anywhere):
//   a = ddq_d - (q beta/p) sig^(2-p/q)(de) (1 + (lambda/alpha) |e|^(lambda-1)) - k sw(s)
//   u = tau_s/gamma + B^-1 a                                                  (MOTOR side, N m)
// so that s_dot = -(p/(q beta)) |de|^(p/q-1) (k sw(s) - model error).
// Paper gains: beta = 35, p = 5, q = 3, lambda = 7/5, k = 20 (no unit; paper()); alpha is not
// given (1). The default k meets the reaching condition (docs/controllers.md).
//
// The law is NftsmcJoint<Scalar> (double on the host, float on a Cortex-M4F; init() returns a
// status); NftsmcJointController is the host's JointController around the double one.
#include <array>
#include <cmath>
#include <limits>

#include "mrm/controllers/command.hpp"

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/jtf_model.hpp"
#include "mrm/controllers/sliding_math.hpp"

namespace mrm {

struct NftsmcGains {
  double beta = 35.0;              // (rad/s)^(p/q) / rad (paper)
  double p = 5.0;                  // (paper)
  double q = 3.0;                  // (paper)
  double lambda = 7.0 / 5.0;       // exponent of e (paper)
  double alpha = 1.0;              // rad^(lambda-1), weight 1/alpha of sig^lambda(e) (not in the paper)
  double k = 117.0;                // rad/s^2, switching gain: 1.2 x the bound of what it must reject
                                   // on the shipped arms under the paper's disturbance (97.5 rad/s^2;
                                   // switching_bound.hpp); the paper's unit-less 20 is paper()
  double boundary_layer = 1e-3;    // rad (unit of s); only with switching: saturation
  double rotor_inertia = 3.45e-5;  // kg m^2 (default: the module's)
  double gear_ratio = 101.0;       // (default: the module's)

  // The paper's values (beta, p, q, lambda, k = 20 read as rad/s^2) and alpha = 1, boundary
  // layer 1e-3 where it is silent.
  static NftsmcGains paper();
  GainCheck check() const noexcept;  // allocates nothing (the firmware path)
  GainProblem validate() const { return to_problem(check()); }
  static const std::array<GainField<NftsmcGains>, 9>& fields();
};

// s of the surface above (the literal formula, std::pow for each power).
double nftsmc_surface(const NftsmcGains& g, double e, double de) noexcept;
// The commanded error acceleration a - ddq_d of the law above, given sw(s) (literal formula).
double nftsmc_error_acceleration(const NftsmcGains& g, double e, double de, double sw_s) noexcept;

// The same surface and law with two powers per evaluation instead of four, and the gains
// divided once (in double, then rounded to the Scalar): |e|^(lambda-1) gives both
// sig^lambda(e) = sgn(e) |e| |e|^(lambda-1) and the weight 1 + (lambda/alpha) |e|^(lambda-1); for
// p/q = 3/2, 4/3 or 5/3 (the default) one sqrt or cbrt of |de| gives both sig^(p/q)(de) and
// sig^(2-p/q)(de), otherwise |de|^(2-p/q) is a std::pow and |de|^(p/q) = |de| (|de| / |de|^(2-p/q)).
// Agrees with nftsmc_surface() and nftsmc_error_acceleration() to round-off
// (tests/test_ctl_fast_paths.cpp).
template <class Scalar>
class BasicNftsmcLaw {
 public:
  BasicNftsmcLaw() noexcept = default;  // all zero until constructed from gains
  explicit BasicNftsmcLaw(const NftsmcGains& g) noexcept
      : r_(static_cast<Scalar>(g.p / g.q)),
        inv_alpha_(static_cast<Scalar>(1.0 / g.alpha)),
        inv_beta_(static_cast<Scalar>(1.0 / g.beta)),
        minus_beta_over_r_(static_cast<Scalar>(-(g.beta / (g.p / g.q)))),
        lambda_over_alpha_(static_cast<Scalar>(g.lambda / g.alpha)),
        k_(static_cast<Scalar>(g.k)),
        e_power_(static_cast<Scalar>(g.lambda - 1.0)),
        r_power_(static_cast<Scalar>(g.p / g.q)),
        two_minus_r_(static_cast<Scalar>(2.0 - g.p / g.q)) {}
  struct Terms {
    Scalar s = Scalar(0);           // the surface
    Scalar equivalent = Scalar(0);  // -(q beta/p) sig^(2-p/q)(de) (1 + (lambda/alpha) |e|^(lambda-1))
  };
  Terms evaluate(Scalar e, Scalar de) const noexcept {
    const Scalar ae = std::abs(e);
    const Scalar e_pow = e_power_.abs_pow(ae);  // |e|^(lambda-1); lambda >= 1 (pow(0, 0) = 1)
    const Scalar sig_lambda_e = std::copysign(ae * e_pow, e);
    const Scalar ad = std::abs(de);
    Scalar pow_r = Scalar(0), pow_2_minus_r = Scalar(0);  // |de|^(p/q), |de|^(2-p/q)
    // p/q = num/den with 1 < p/q < 2, so 2 - p/q = (2 den - num)/den.
    const int num = r_power_.numerator(), den = r_power_.denominator();
    if (den == 3 && num == 5) {  // the paper's 5/3
      const Scalar root = fast_cbrt(ad);
      pow_r = ad * (root * root);
      pow_2_minus_r = root;
    } else if (den == 3 && num == 4) {
      const Scalar root = fast_cbrt(ad);
      pow_r = ad * root;
      pow_2_minus_r = root * root;
    } else if (den == 2) {  // 3/2
      const Scalar root = std::sqrt(ad);
      pow_r = ad * root;
      pow_2_minus_r = root;
    } else {
      pow_2_minus_r = std::pow(ad, two_minus_r_);
      pow_r =
          ad > Scalar(0) && ad < std::numeric_limits<Scalar>::infinity() ? ad * (ad / pow_2_minus_r) : std::pow(ad, r_);
    }
    Terms t;
    t.s = e + sig_lambda_e * inv_alpha_ + std::copysign(pow_r, de) * inv_beta_;
    t.equivalent = minus_beta_over_r_ * std::copysign(pow_2_minus_r, de) * (Scalar(1) + lambda_over_alpha_ * e_pow);
    return t;
  }
  // a - ddq_d = equivalent - k sw(s).
  Scalar error_acceleration(const Terms& t, Scalar sw_s) const noexcept { return t.equivalent - k_ * sw_s; }

 private:
  Scalar r_ = Scalar(0), inv_alpha_ = Scalar(0), inv_beta_ = Scalar(0), minus_beta_over_r_ = Scalar(0),
         lambda_over_alpha_ = Scalar(0), k_ = Scalar(0);
  BasicFixedPower<Scalar> e_power_{Scalar(1)};  // |e|^(lambda-1)
  BasicFixedPower<Scalar> r_power_{Scalar(1)};  // classifies p/q
  Scalar two_minus_r_ = Scalar(0);
};
using NftsmcLaw = BasicNftsmcLaw<double>;

// u = tau_s/gamma + B^-1 (ddq_d - (q beta/p) sig^(2-p/q)(de) (1 + (lambda/alpha)|e|^(lambda-1)) - k sw(s)),
// s = e + (1/alpha) sig^lambda(e) + (1/beta) sig^(p/q)(de), in Scalar arithmetic. gains.k in
// rad/s^2 at the joint (the factory converts a motor-side k).
template <class Scalar>
class NftsmcJoint {
 public:
  using Signals = BasicJointSignals<Scalar>;
  NftsmcJoint() noexcept = default;  // not ready until init() succeeded
  GainCheck init(const NftsmcGains& gains, Switching switching) noexcept {
    if (const GainCheck c = gains.check()) return c;
    if (const GainCheck c = gains_in_precision<Scalar>(gains)) return c;
    const Scalar B = static_cast<Scalar>(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio));
    if (!(std::isfinite(B) && B > Scalar(0)))
      return {"rotor_inertia", "rotor_inertia x gear_ratio whose inverse the law's precision can represent",
              "gear_ratio"};
    law_ = BasicNftsmcLaw<Scalar>(gains);
    B_ = B;
    gear_ratio_ = static_cast<Scalar>(gains.gear_ratio);
    switching_ = {switching, static_cast<Scalar>(gains.boundary_layer)};
    return {};
  }
  void reset(const Signals& initial) noexcept {
    s_ = law_.evaluate(initial.q - initial.q_ref, initial.dq - initial.dq_ref).s;
  }
  ControlStatus update(const Signals& in, Scalar dt, Scalar& u) noexcept {
    if (!(std::isfinite(dt) && dt > Scalar(0))) return ControlStatus::invalid_period;
    const Scalar e = in.q - in.q_ref;
    const Scalar de = in.dq - in.dq_ref;
    const typename BasicNftsmcLaw<Scalar>::Terms terms = law_.evaluate(e, de);
    s_ = terms.s;
    const Scalar a = in.ddq_ref + law_.error_acceleration(terms, switching_(s_));
    const Scalar command = jtf_command(B_, in.tau_s, gear_ratio_, a);
    if (!accept_command(command, u)) return ControlStatus::non_finite;
    return ControlStatus::ok;
  }
  static constexpr int diagnostic_count() noexcept { return 1; }
  static const char* diagnostic_name(int k) noexcept { return k == 0 ? "s" : ""; }
  Scalar diagnostic(int k) const noexcept { return k == 0 ? s_ : Scalar(0); }

 private:
  BasicNftsmcLaw<Scalar> law_;
  Scalar B_ = Scalar(0), gear_ratio_ = Scalar(0);
  BasicSwitchingFunction<Scalar> switching_;
  Scalar s_ = Scalar(0);
};

// The host's nftsmc JointController: NftsmcJoint<double>.
class NftsmcJointController final : public JointController {
 public:
  // gains.k in rad/s^2 at the joint (the factory converts a motor-side k). Throws
  // std::invalid_argument if gains.validate() fails.
  NftsmcJointController(const NftsmcGains& gains, Switching switching);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override { return NftsmcJoint<double>::diagnostic_count(); }
  const char* diagnostic_name(int k) const noexcept override { return NftsmcJoint<double>::diagnostic_name(k); }
  double diagnostic(int k) const noexcept override { return joint_.diagnostic(k); }

 private:
  NftsmcJoint<double> joint_;
};

}  // namespace mrm
