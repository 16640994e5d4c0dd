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
#include <array>

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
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
  GainProblem validate() const;
  static const std::array<GainField<NftsmcGains>, 9>& fields();
};

// s of the surface above (the literal formula, std::pow for each power).
double nftsmc_surface(const NftsmcGains& g, double e, double de) noexcept;
// The commanded error acceleration a - ddq_d of the law above, given sw(s) (literal formula).
double nftsmc_error_acceleration(const NftsmcGains& g, double e, double de, double sw_s) noexcept;

// The same surface and law with two powers per evaluation instead of four, and the gains
// divided once: |e|^(lambda-1) gives both sig^lambda(e) = sgn(e) |e| |e|^(lambda-1) and the
// weight 1 + (lambda/alpha) |e|^(lambda-1); for p/q = 3/2, 4/3 or 5/3 (the default) one sqrt or
// cbrt of |de| gives both sig^(p/q)(de) and sig^(2-p/q)(de), otherwise |de|^(2-p/q) is a
// std::pow and |de|^(p/q) = |de| (|de| / |de|^(2-p/q)). Agrees with nftsmc_surface() and
// nftsmc_error_acceleration() to round-off (tests/test_ctl_fast_paths.cpp).
class NftsmcLaw {
 public:
  explicit NftsmcLaw(const NftsmcGains& g) noexcept;
  struct Terms {
    double s = 0.0;           // the surface
    double equivalent = 0.0;  // -(q beta/p) sig^(2-p/q)(de) (1 + (lambda/alpha) |e|^(lambda-1))
  };
  Terms evaluate(double e, double de) const noexcept;
  // a - ddq_d = equivalent - k sw(s).
  double error_acceleration(const Terms& t, double sw_s) const noexcept { return t.equivalent - k_ * sw_s; }

 private:
  double r_, inv_alpha_, inv_beta_, minus_beta_over_r_, lambda_over_alpha_, k_;
  FixedPower e_power_;  // |e|^(lambda-1)
  FixedPower r_power_;  // classifies p/q
  double two_minus_r_;
};

// u = tau_s/gamma + B^-1 (ddq_d - (q beta/p) sig^(2-p/q)(de) (1 + (lambda/alpha)|e|^(lambda-1)) - k sw(s)),
// s = e + (1/alpha) sig^lambda(e) + (1/beta) sig^(p/q)(de).
class NftsmcJointController final : public JointController {
 public:
  // gains.k in rad/s^2 at the joint (the factory converts a motor-side k).
  NftsmcJointController(const NftsmcGains& gains, Switching switching);
  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override { return 1; }
  const char* diagnostic_name(int k) const noexcept override { return k == 0 ? "s" : ""; }
  double diagnostic(int k) const noexcept override { return k == 0 ? s_ : 0.0; }

 private:
  NftsmcGains gains_;
  NftsmcLaw law_;
  double B_;
  SwitchingFunction switching_;
  double s_ = 0.0;
};

}  // namespace mrm
