#pragma once
// The proposed controller: neural adaptive integral terminal sliding-mode control with a
// nonlinear disturbance observer, a neural saturation compensator and a super-twisting term
// (paper Eq. 7-32), one instance per joint module (decentralized).
//
// Per joint, with e = q - q_d, B = 1/(I_m gamma), sw(s) = sgn(s) (Eq. 28) or sat(s/phi):
//   chi   = de + lambda e                                                 (Eq. 7)
//   s     = chi + I,   I_dot = mu sig^a1(chi) + nu sig^a2(c)              (Eq. 9)
//   F_hat = W_f^T Phi(q, dq),  p_hat = W_p^T Phi(|s|),  Gamma_hat = W_G^T Phi(q_d, dq_d)
//                                                                  (Eq. 12, 15, 23; N m for Gamma)
//   Omega_hat = vartheta + sigma s                                        (Eq. 17)
//   r     = (p_hat + eps_hat) sw(s) + k1 sig^1/2(s) + xi                 (rad/s^2; Eq. 26-27)
//   c     : c + nu sig^a2(c) = -mu sig^a1(chi)   (the chi_dot of the sliding manifold, decision (a))
//   u     = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat - r)
//                     (Eq. 25-27 with decisions (a), (b); MOTOR side, N m; control_law_eq25_manifold)
// That is the default (loop_resolution: manifold). The alternative loop_resolution: full puts r
// inside the c-equation, c + nu sig^a2(c) = -mu sig^a1(chi) - r, and then
// u = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat) (control_law_eq25);
// docs/controllers.md, decision (a), says why the default is the manifold law.
// then the states advance by explicit Euler over dt with the values at t_k and this u:
//   vartheta_dot = -sigma [ B (u + Gamma_hat) + p_hat sw(s) - B tau_s/gamma + F_hat - ddq_d
//                          + lambda de + mu sig^a1(chi) + nu sig^a2(c) + Omega_hat ]   (Eq. 17, (c))
//   W_f_dot = xi_f s Phi_f,  W_p_dot = xi_p |s| Phi_p,  W_G_dot = xi_G B s Phi_G,
//   eps_hat_dot = Psi |s|,   xi_dot = k2 sw(s)                                   (Eq. 29-32, 27)
// (with optional leakage / projection on W_f, W_p, W_Gamma and eps_hat, decision (d)).
// docs/controllers.md gives the equation-to-function table and the reasons for (a)-(e).
#include <array>
#include <limits>
#include <vector>

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/nn_itsmc_parts.hpp"

namespace mrm {

// Defaults: the engineered values of docs/controllers.md, "Engineered defaults" (each derived
// there, with the measurement that shows the paper's value defeats its own part); paper() holds
// the paper's literal values (preset: paper). Units of s: rad/s; of F_hat, p_hat, eps_hat: rad/s^2.
struct NnItsmcGains {
  double lambda = 10.0;          // 1/s, Eq. 7
  double mu = 10.0;              // Eq. 9 (unit (rad/s)^(1-a1) / s)
  double nu = 3.0;               // Eq. 9 (unit (rad/s^2)^(1-a2))
  double alpha1 = 0.5;           // Eq. 9; < 1: terminal near chi = 0 (paper: 3, weak there), (a)
  double alpha2 = 5.0 / 3.0;     // Eq. 9, 1 < alpha2 < 2
  double sigma = 15.0;           // 1/s, observer gain, Eq. 17
  double k1 = 15.0;              // super-twisting, Eq. 27
  double k2 = 10.0;              // super-twisting, Eq. 27
  double rbf_width = 3.0;        // b of Eq. 5 (the F and Gamma networks)
  double rbf_centre_min = -2.0;  // their centres, evenly spaced over [min, max], 5 nodes
  double rbf_centre_max = 2.0;
  double p_width = 0.25;      // the p network's b and centres, over the |s| >= 0 it sees (rad/s),
  double p_centre_min = 0.0;  // spacing = width (paper: [-2, 2] and 3, rank 1 on its inputs), (c)
  double p_centre_max = 1.0;
  double xi_f = 250.0;             // Eq. 29; = xi_gamma B^2 (paper: 0.003, no measurable effect), (b)
  double xi_p = 1500.0;            // Eq. 30; the paper's 500 x |Phi_p(0)|^2 ratio of the layouts, (c)
  double xi_gamma = 0.003;         // Eq. 31
  double psi = 100.0;              // Eq. 32
  double rotor_inertia = 3.45e-5;  // kg m^2, I_m (default: the module's)
  double gear_ratio = 101.0;       // gamma (default: the module's)
  // Decision (d), anti-windup (paper: none): sigma-modification of W_f, W_p, W_Gamma and eps_hat,
  // and projections that keep every estimate within the rated authority B u_rated = 144 rad/s^2
  // (0.5 N m) of the shipped modules. A bound of +inf (paper()) is no projection.
  double leakage = 1.0;          // 1/s
  double w_f_max = 35.0;         // per W_f weight: |F_hat| <= 35 x 4.07 = 142 rad/s^2
  double w_p_max = 25.0;         // per W_p weight: p_hat <= 25 x 2.48 = 62 rad/s^2
  double w_gamma_max = 0.12;     // per W_Gamma weight, N m: |Gamma_hat| <= 0.12 x 4.07 = 0.49 N m
  double eps_max = 70.0;         // eps_hat, rad/s^2 (p_hat + eps_hat <= 132 < 144)
  double boundary_layer = 0.01;  // same unit as s (rad/s); used only with switching: saturation

  // The paper's literal values (Section 5; leakage 0, no projection), as before the defaults changed.
  static NnItsmcGains paper();
  // Empty when valid (Eq. 9's exponent conditions, positive gains, rates >= 0, width > 0...).
  GainProblem validate() const;
  static const std::array<GainField<NnItsmcGains>, 26>& fields();
};

enum class LoopResolution { manifold, full };

struct NnItsmcOptions {
  // Ablation switches: false turns the part off (its term is 0, its state is not updated).
  bool observer = true;                   // Omega_hat, Eq. 16-19
  bool f_network = true;                  // F_hat, Eq. 11-13, 29
  bool p_network = true;                  // p_hat, Eq. 14-15, 30
  bool compensator = true;                // Gamma_hat, Eq. 20-24, 31
  bool super_twisting = true;             // k1 sig^1/2(s) + xi, Eq. 27
  bool eps_adaptation = true;             // eps_hat, Eq. 32
  Switching switching = Switching::sign;  // decision (e)
  // Decision (a): which chi_dot Eq. (9), (17) and (26) use (docs/controllers.md).
  //  manifold: c solves c + nu sig^a2(c) = -mu sig^a1(chi), the chi_dot of the sliding
  //            manifold; the switching and super-twisting terms act on the acceleration
  //            additively, exactly as Eq. (26)-(27) write them (default);
  //  full:     c solves c + nu sig^a2(c) = w with those terms inside w.
  LoopResolution loop_resolution = LoopResolution::manifold;
};

// One joint of the proposed controller: the law in the file comment above (the manifold law
// unless options.loop_resolution is full), computed from the states at t_k, after which the
// states advance to t_{k+1}.
class NnItsmcJointController final : public JointController {
 public:
  // Throws std::invalid_argument if gains.validate() fails (the factory reports InputError first).
  NnItsmcJointController(const NnItsmcGains& gains, const NnItsmcOptions& options);

  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override;
  const char* diagnostic_name(int k) const noexcept override;
  double diagnostic(int k) const noexcept override;

  const NnItsmcGains& gains() const noexcept { return gains_; }
  double B() const noexcept { return B_; }

 private:
  NnItsmcGains gains_;
  NnItsmcOptions options_;
  double B_;
  FixedPower alpha1_;  // sig^a1 and the c-equation's a2, their special cases found once
  FixedPower alpha2_;
  SwitchingFunction switching_;
  itsmc::IntegralTerminalSurface surface_;
  itsmc::AdaptiveRbfEstimator<2> f_net_;      // inputs (q, dq)
  itsmc::AdaptiveRbfEstimator<1> p_net_;      // input |s|
  itsmc::AdaptiveRbfEstimator<2> gamma_net_;  // inputs (q_d, dq_d)
  itsmc::DisturbanceObserver observer_;
  itsmc::SuperTwisting twisting_;
  double eps_hat_ = 0.0;
  // Last values, for diagnostics.
  double chi_ = 0.0, s_ = 0.0, chi_dot_cmd_ = 0.0, f_hat_ = 0.0, p_hat_ = 0.0, gamma_hat_ = 0.0, omega_hat_ = 0.0;
};

}  // namespace mrm
