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
//
// The law is NnItsmcJoint<Scalar>: double on the host and a Cortex-M7, float on a Cortex-M4F
// (docs/embedded.md), initialised by init() with a status (no exceptions, no allocation), no
// virtual functions. NnItsmcJointController is the host's JointController around the double one.
#include <array>
#include <cmath>
#include <limits>

#include "mrm/controllers/command.hpp"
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
  // check() allocates nothing (the firmware path); validate() is the same as strings.
  GainCheck check() const noexcept;
  GainProblem validate() const { return to_problem(check()); }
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

// One joint of the proposed controller in Scalar arithmetic: the law in the file comment above
// (the manifold law unless options.loop_resolution is full), computed from the states at t_k,
// after which the states advance to t_{k+1}. Gains are converted to Scalar once, in init().
template <class Scalar>
class NnItsmcJoint {
 public:
  using Signals = BasicJointSignals<Scalar>;
  static constexpr std::array<const char*, 10> kDiagnostics = {
      "s", "chi", "chi_dot_cmd", "omega_hat", "f_hat", "p_hat", "gamma_hat", "eps_hat", "xi", "integral"};

  // Not ready until init() succeeded.
  NnItsmcJoint() noexcept = default;
  // Validates the gains (check(), then gains_in_precision<Scalar>) and sets the law up; on a
  // problem returns it and leaves *this not ready. Allocates and throws nothing.
  GainCheck init(const NnItsmcGains& gains, const NnItsmcOptions& options) noexcept;
  // Called once before the first update with the signals at t = 0 (u_prev = 0).
  void reset(const Signals& initial) noexcept;
  // One control period (JointController::update's contract); u: MOTOR-side torque, N m.
  ControlStatus update(const Signals& in, Scalar dt, Scalar& u) noexcept;
  // update() of n joints (joints[i] with in[i], u[i], status[i]; dt shared), their operations
  // interleaved: each joint's first part, then the iterations of their c-equation solves in
  // turn, then each joint's last part, so that the chains of divisions of different joints
  // overlap in the processor. Every joint computes the same operations on the same operands as
  // in update(): the same bits (tests/test_ctl_lockstep.cpp).
  static void update_lockstep(NnItsmcJoint* const* joints, const Signals* in, int n, Scalar dt, Scalar* u,
                              ControlStatus* status) noexcept;
  static constexpr int diagnostic_count() noexcept { return static_cast<int>(kDiagnostics.size()); }
  static const char* diagnostic_name(int k) noexcept {
    return k >= 0 && k < diagnostic_count() ? kDiagnostics[static_cast<std::size_t>(k)] : "";
  }
  Scalar diagnostic(int k) const noexcept;
  Scalar B() const noexcept { return B_; }

 private:
  // The gains the update uses, in Scalar.
  struct Params {
    Scalar lambda, mu, nu, gear_ratio, xi_f, xi_p, xi_gamma, psi, leakage, w_f_max, w_p_max, w_gamma_max, eps_max;
  };
  // What begin_update() leaves for finish_update().
  struct Pending {
    Scalar de, sw_s, eps_hat, twisting, sig_a1_chi;
    Scalar w;  // the right side of c's equation
  };
  // update() in its parts: begin_update() (the surface, the estimates, c's equation), the solve
  // of c's equation, finish_update() (the command, the states' advance). update() solves in one
  // go (itsmc::solve_chi_dot_command: one dispatch, the iterations in registers; the MCU's path);
  // update_lockstep() steps the joints' solves (itsmc::BasicChiDotSolve) in turn. Both run the
  // same operations on the same operands. Inlined into both (the MCU's update is one function).
  [[gnu::always_inline]] inline void begin_update(const Signals& in, Pending& pending) noexcept;
  [[gnu::always_inline]] inline ControlStatus finish_update(const Signals& in, Scalar dt, const Pending& pending,
                                                            const itsmc::BasicChiDotCommand<Scalar>& cmd,
                                                            Scalar& u) noexcept;
  static constexpr int kLockstepChunk = 8;  // joints interleaved at a time (their Pending on the stack)

  Params g_{};
  NnItsmcOptions options_;
  Scalar B_ = Scalar(0);
  BasicFixedPower<Scalar> alpha1_{Scalar(1)};  // sig^a1 and the c-equation's a2, their special cases found once
  BasicFixedPower<Scalar> alpha2_{Scalar(1)};
  BasicSwitchingFunction<Scalar> switching_;
  itsmc::BasicIntegralTerminalSurface<Scalar> surface_;
  itsmc::AdaptiveRbfEstimator<2, Scalar> f_net_;      // inputs (q, dq)
  itsmc::AdaptiveRbfEstimator<1, Scalar> p_net_;      // input |s|
  itsmc::AdaptiveRbfEstimator<2, Scalar> gamma_net_;  // inputs (q_d, dq_d)
  itsmc::BasicDisturbanceObserver<Scalar> observer_;
  itsmc::BasicSuperTwisting<Scalar> twisting_;
  Scalar eps_hat_ = Scalar(0);
  // Last values, for diagnostics.
  Scalar chi_ = Scalar(0), s_ = Scalar(0), chi_dot_cmd_ = Scalar(0), f_hat_ = Scalar(0), p_hat_ = Scalar(0),
         gamma_hat_ = Scalar(0), omega_hat_ = Scalar(0);
};

// The host's nn_itsmc JointController: NnItsmcJoint<double>.
class NnItsmcJointController final : public JointController {
 public:
  // Throws std::invalid_argument if gains.validate() fails (the factory reports InputError first).
  NnItsmcJointController(const NnItsmcGains& gains, const NnItsmcOptions& options);

  void reset(const JointSignals& initial) noexcept override;
  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override;
  int diagnostic_count() const noexcept override { return NnItsmcJoint<double>::diagnostic_count(); }
  const char* diagnostic_name(int k) const noexcept override { return NnItsmcJoint<double>::diagnostic_name(k); }
  double diagnostic(int k) const noexcept override;

  const NnItsmcGains& gains() const noexcept { return gains_; }
  double B() const noexcept { return joint_.B(); }
  // update() of n of them at once, interleaved (NnItsmcJoint::update_lockstep): the same bits
  // as n update() calls. laws: n pointers of scratch (no allocation here).
  static void update_lockstep(NnItsmcJointController* const* joints, NnItsmcJoint<double>** laws,
                              const JointSignals* in, int n, double dt, double* u, ControlStatus* status) noexcept;

 private:
  NnItsmcGains gains_;
  NnItsmcJoint<double> joint_;
};

// ---- NnItsmcJoint's definitions (instantiated for double in nn_itsmc_law.cpp) --------------------

template <class Scalar>
GainCheck NnItsmcJoint<Scalar>::init(const NnItsmcGains& gains, const NnItsmcOptions& options) noexcept {
  if (const GainCheck c = gains.check()) return c;
  if (const GainCheck c = gains_in_precision<Scalar>(gains)) return c;
  const auto S = [](double x) { return static_cast<Scalar>(x); };
  const Scalar B = S(1.0 / (gains.rotor_inertia * gains.gear_ratio));  // in double, rounded once
  if (!(std::isfinite(B) && B > Scalar(0)))
    return {"rotor_inertia", "rotor_inertia x gear_ratio whose inverse the law's precision can represent",
            "gear_ratio"};
  NnItsmcJoint next;
  next.g_ = {S(gains.lambda),  S(gains.mu),          S(gains.nu),     S(gains.gear_ratio), S(gains.xi_f),
             S(gains.xi_p),    S(gains.xi_gamma),    S(gains.psi),    S(gains.leakage),    S(gains.w_f_max),
             S(gains.w_p_max), S(gains.w_gamma_max), S(gains.eps_max)};
  next.options_ = options;
  next.B_ = B;
  next.alpha1_ = BasicFixedPower<Scalar>(S(gains.alpha1));
  next.alpha2_ = BasicFixedPower<Scalar>(S(gains.alpha2));
  next.switching_ = {options.switching, S(gains.boundary_layer)};
  // Validated gains give valid bases (finite centres, width > 0, also after rounding).
  if (!next.f_net_.init_diagonal(S(gains.rbf_centre_min), S(gains.rbf_centre_max), S(gains.rbf_width)) ||
      !next.gamma_net_.init_diagonal(S(gains.rbf_centre_min), S(gains.rbf_centre_max), S(gains.rbf_width)))
    return {"rbf_width", "a finite number > 0", ""};
  if (!next.p_net_.init_diagonal(S(gains.p_centre_min), S(gains.p_centre_max), S(gains.p_width)))
    return {"p_width", "a finite number > 0", ""};
  next.observer_ = itsmc::BasicDisturbanceObserver<Scalar>(S(gains.sigma));
  next.twisting_ = itsmc::BasicSuperTwisting<Scalar>(S(gains.k1), S(gains.k2));
  *this = next;
  return {};
}

template <class Scalar>
void NnItsmcJoint<Scalar>::reset(const Signals& initial) noexcept {
  surface_.reset();
  f_net_.reset();
  p_net_.reset();
  gamma_net_.reset();
  twisting_.reset();
  eps_hat_ = Scalar(0);
  chi_ = itsmc::filtered_error_eq7(initial.q - initial.q_ref, initial.dq - initial.dq_ref, g_.lambda);
  s_ = surface_.sliding_variable(chi_);
  // Omega_hat(0) = 0; non-finite initial signals must not poison the observer state for good.
  observer_.reset(std::isfinite(s_) ? s_ : Scalar(0));
  chi_dot_cmd_ = f_hat_ = p_hat_ = gamma_hat_ = omega_hat_ = Scalar(0);
}

template <class Scalar>
ControlStatus NnItsmcJoint<Scalar>::update(const Signals& in, Scalar dt, Scalar& u) noexcept {
  if (!(std::isfinite(dt) && dt > Scalar(0))) return ControlStatus::invalid_period;
  Pending pending;
  begin_update(in, pending);
  return finish_update(in, dt, pending, itsmc::solve_chi_dot_command(pending.w, g_.nu, alpha2_), u);
}

template <class Scalar>
void NnItsmcJoint<Scalar>::update_lockstep(NnItsmcJoint* const* joints, const Signals* in, int n, Scalar dt, Scalar* u,
                                           ControlStatus* status) noexcept {
  if (!(std::isfinite(dt) && dt > Scalar(0))) {
    for (int i = 0; i < n; ++i) status[i] = ControlStatus::invalid_period;
    return;
  }
  for (int first = 0; first < n; first += kLockstepChunk) {
    const int m = n - first < kLockstepChunk ? n - first : kLockstepChunk;
    Pending pending[kLockstepChunk];
    itsmc::BasicChiDotSolve<Scalar> solve[kLockstepChunk];
    for (int i = 0; i < m; ++i) joints[first + i]->begin_update(in[first + i], pending[i]);
    for (int i = 0; i < m; ++i) solve[i].start(pending[i].w, joints[first + i]->g_.nu, joints[first + i]->alpha2_);
    for (bool stepped = true; stepped;) {
      stepped = false;
      for (int i = 0; i < m; ++i) {
        if (solve[i].done()) continue;
        solve[i].step();
        stepped = true;
      }
    }
    for (int i = 0; i < m; ++i)
      status[first + i] =
          joints[first + i]->finish_update(in[first + i], dt, pending[i], solve[i].result(), u[first + i]);
  }
}

template <class Scalar>
void NnItsmcJoint<Scalar>::begin_update(const Signals& in, Pending& pending) noexcept {
  const Params& g = g_;
  using Input2 = typename itsmc::AdaptiveRbfEstimator<2, Scalar>::Basis::Input;
  using Input1 = typename itsmc::AdaptiveRbfEstimator<1, Scalar>::Basis::Input;

  // 1. Surface and estimates from the signals and states at t_k.
  const Scalar e = in.q - in.q_ref;
  const Scalar de = in.dq - in.dq_ref;
  chi_ = itsmc::filtered_error_eq7(e, de, g.lambda);
  s_ = surface_.sliding_variable(chi_);
  const Scalar sw_s = switching_(s_);
  const Scalar zero = Scalar(0);
  f_hat_ = options_.f_network ? f_net_.estimate(Input2(in.q, in.dq)) : zero;
  p_hat_ = options_.p_network ? p_net_.estimate(Input1(std::abs(s_))) : zero;
  gamma_hat_ = options_.compensator ? gamma_net_.estimate(Input2(in.q_ref, in.dq_ref)) : zero;
  omega_hat_ = options_.observer ? observer_.estimate(s_) : zero;
  const Scalar eps_hat = options_.eps_adaptation ? eps_hat_ : zero;
  const Scalar twisting = options_.super_twisting ? twisting_.term(s_) : zero;

  // 2. The chi_dot the law asks for (decision (a)): the right side of its c-equation.
  const Scalar sig_a1_chi = alpha1_.sig(chi_);  // sig^a1(chi), shared by w, Eq. 9 and Eq. 17
  pending.w = options_.loop_resolution == LoopResolution::manifold
                  ? itsmc::chi_dot_demand_from_power(sig_a1_chi, zero, zero, zero, zero, g.mu)
                  : itsmc::chi_dot_demand_from_power(sig_a1_chi, sw_s, p_hat_, eps_hat, twisting, g.mu);
  pending.de = de;
  pending.sw_s = sw_s;
  pending.eps_hat = eps_hat;
  pending.twisting = twisting;
  pending.sig_a1_chi = sig_a1_chi;
}

template <class Scalar>
ControlStatus NnItsmcJoint<Scalar>::finish_update(const Signals& in, Scalar dt, const Pending& pending,
                                                  const itsmc::BasicChiDotCommand<Scalar>& cmd, Scalar& u) noexcept {
  const Params& g = g_;
  const Scalar de = pending.de, sw_s = pending.sw_s, eps_hat = pending.eps_hat, twisting = pending.twisting;
  const Scalar sig_a1_chi = pending.sig_a1_chi;

  // 2. (continued) The command (Eq. 25-27, decisions (a), (b)).
  const Scalar robust = (p_hat_ + eps_hat) * sw_s + twisting;  // rad/s^2
  chi_dot_cmd_ = cmd.c;
  const Scalar command = options_.loop_resolution == LoopResolution::manifold
                             ? itsmc::control_law_eq25_manifold(B_, in.tau_s, g.gear_ratio, gamma_hat_, in.ddq_ref,
                                                                g.lambda, de, chi_dot_cmd_, f_hat_, omega_hat_, robust)
                             : itsmc::control_law_eq25(B_, in.tau_s, g.gear_ratio, gamma_hat_, in.ddq_ref, g.lambda, de,
                                                       chi_dot_cmd_, f_hat_, omega_hat_);
  // sig^a2(c), from the solver (Eq. 9 and 17 use the same c).
  const itsmc::BasicSurfacePowers<Scalar> powers{sig_a1_chi, std::copysign(cmd.abs_pow_a2, cmd.c)};
  if (!accept_command(command, u)) return ControlStatus::non_finite;

  // 3. Advance every enabled state to t_{k+1} (explicit Euler, values at t_k, the command u).
  surface_.advance(dt, itsmc::surface_integrand_eq9(powers, g.mu, g.nu));
  if (options_.observer) {
    // Decision (c): B tau with tau = u + Gamma_hat, the controller's own command plus its own
    // saturation estimate (the applied torque is not measured).
    const Scalar bracket = itsmc::observer_bracket_eq17(B_, u + gamma_hat_, p_hat_, sw_s, in.tau_s, g.gear_ratio,
                                                        f_hat_, in.ddq_ref, g.lambda, de, g.mu, g.nu, powers);
    observer_.advance(dt, bracket, omega_hat_);
  }
  if (options_.f_network)
    f_net_.adapt(itsmc::weight_rate_f_eq29(g.xi_f, s_, f_net_.activations()), g.leakage, g.w_f_max, dt);
  if (options_.p_network)
    p_net_.adapt(itsmc::weight_rate_p_eq30(g.xi_p, s_, p_net_.activations()), g.leakage, g.w_p_max, dt);
  if (options_.compensator)
    gamma_net_.adapt(itsmc::weight_rate_gamma_eq31(g.xi_gamma, B_, s_, gamma_net_.activations()), g.leakage,
                     g.w_gamma_max, dt);
  if (options_.eps_adaptation)
    eps_hat_ =
        itsmc::euler_step_with_leakage(eps_hat_, itsmc::switching_bound_rate_eq32(g.psi, s_), g.leakage, g.eps_max, dt);
  if (options_.super_twisting) twisting_.advance(dt, sw_s);
  return ControlStatus::ok;
}

template <class Scalar>
Scalar NnItsmcJoint<Scalar>::diagnostic(int k) const noexcept {
  switch (k) {
    case 0:
      return s_;
    case 1:
      return chi_;
    case 2:
      return chi_dot_cmd_;
    case 3:
      return omega_hat_;
    case 4:
      return f_hat_;
    case 5:
      return p_hat_;
    case 6:
      return gamma_hat_;
    case 7:
      return options_.eps_adaptation ? eps_hat_ : Scalar(0);
    case 8:
      return options_.super_twisting ? twisting_.xi() : Scalar(0);
    case 9:
      return surface_.integral();
    default:
      return Scalar(0);
  }
}

extern template class NnItsmcJoint<double>;

}  // namespace mrm
