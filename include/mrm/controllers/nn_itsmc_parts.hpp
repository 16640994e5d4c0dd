#pragma once
// The parts of the proposed controller (paper Eq. 7-32), one equation per named function, so
// that each can be tested against its equation (tests/test_ctl_nn_itsmc_parts.cpp) and the
// controller (nn_itsmc.hpp) reads as their composition. Notation as in the paper, per joint i
// (subscript dropped): e = q - q_d, B = 1/(I_m gamma), s the sliding variable, sw(s) the
// switching function (sgn of Eq. 28 by default, see sliding_math.hpp).
//
// Everything here is noexcept and allocation-free, and templated on the Scalar of the arithmetic
// (double on the host; float on a Cortex-M4F; precision.hpp); the names without `Basic` are the
// double ones.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mrm/controllers/precision.hpp"
#include "mrm/controllers/rbf_network.hpp"
#include "mrm/controllers/scalar.hpp"
#include "mrm/controllers/sliding_math.hpp"

namespace mrm::itsmc {

// ---- Sliding surface (Eq. 7-10) -------------------------------------------------------------

// Eq. (7): filtered tracking error chi = de + lambda e.
template <LawScalar Scalar>
inline Scalar filtered_error_eq7(Scalar e, Same<Scalar> de, Same<Scalar> lambda) noexcept {
  return de + lambda * e;
}

// The two fractional powers that Eq. (9), (17) and (26) share. The controller computes them
// once per update (sig^a2(c) comes with the root c, solve_chi_dot_command()); the overloads
// taking (chi, chi_dot, alpha1, alpha2) compute them with sig() and are the literal formulas.
template <class Scalar>
struct BasicSurfacePowers {
  Scalar sig_a1_chi = Scalar(0);      // sig^a1(chi)
  Scalar sig_a2_chi_dot = Scalar(0);  // sig^a2(chi_dot)
};
using SurfacePowers = BasicSurfacePowers<double>;

// Eq. (9), the integrand: mu sig^a1(chi) + nu sig^a2(chi_dot). chi_dot is the commanded
// chi_dot (decision (a), docs/controllers.md), never a differentiated signal.
template <LawScalar Scalar>
inline Scalar surface_integrand_eq9(const BasicSurfacePowers<Scalar>& pw, Same<Scalar> mu, Same<Scalar> nu) noexcept {
  return mu * pw.sig_a1_chi + nu * pw.sig_a2_chi_dot;
}
template <LawScalar Scalar>
inline Scalar surface_integrand_eq9(Scalar chi, Same<Scalar> chi_dot, Same<Scalar> mu, Same<Scalar> nu,
                                    Same<Scalar> alpha1, Same<Scalar> alpha2) noexcept {
  return surface_integrand_eq9(BasicSurfacePowers<Scalar>{sig(chi, alpha1), sig(chi_dot, alpha2)}, mu, nu);
}

// Eq. (9): s = chi + integral of the integrand.
template <LawScalar Scalar>
inline Scalar sliding_variable_eq9(Scalar chi, Same<Scalar> integral) noexcept {
  return chi + integral;
}

// The integral of Eq. (9), explicit Euler at the control period. Starts at 0, so s(0) = chi(0).
template <class Scalar>
class BasicIntegralTerminalSurface {
 public:
  void reset() noexcept { integral_ = Scalar(0); }
  Scalar sliding_variable(Scalar chi) const noexcept { return sliding_variable_eq9(chi, integral_); }
  void advance(Scalar dt, Scalar integrand) noexcept { integral_ += dt * integrand; }
  Scalar integral() const noexcept { return integral_; }

 private:
  Scalar integral_ = Scalar(0);
};
using IntegralTerminalSurface = BasicIntegralTerminalSurface<double>;

// ---- Decision (a): the chi_dot the law asks for ----------------------------------------------

// With perfect estimates the law (Eq. 25-27) must make
//   s_dot = chi_dot + mu sig^a1(chi) + nu sig^a2(chi_dot) = -(p_hat + eps_hat) sw(s) - (k1 sig^1/2(s) + xi),
// i.e. chi_dot = c with c + nu sig^a2(c) = w, where
//   w = -mu sig^a1(chi) - (p_hat + eps_hat) sw(s) - (k1 sig^1/2(s) + xi).
// `twisting` is the super-twisting term k1 sig^1/2(s) + xi (0 when that part is off).
template <LawScalar Scalar>
inline Scalar chi_dot_demand_from_power(Scalar sig_a1_chi, Same<Scalar> sw_s, Same<Scalar> p_hat, Same<Scalar> eps_hat,
                                        Same<Scalar> twisting, Same<Scalar> mu) noexcept {
  return -mu * sig_a1_chi - (p_hat + eps_hat) * sw_s - twisting;
}
template <LawScalar Scalar>
inline Scalar chi_dot_demand(Scalar chi, Same<Scalar> sw_s, Same<Scalar> p_hat, Same<Scalar> eps_hat,
                             Same<Scalar> twisting, Same<Scalar> mu, Same<Scalar> alpha1) noexcept {
  return chi_dot_demand_from_power(sig(chi, alpha1), sw_s, p_hat, eps_hat, twisting, mu);
}

// The root c of c + nu sig^a2(c) = w, and |c|^a2 (Eq. 9 and 17 need sig^a2(c) next).
template <class Scalar>
struct BasicChiDotCommand {
  Scalar c = Scalar(0);
  Scalar abs_pow_a2 = Scalar(0);  // |c|^a2
};
using ChiDotCommand = BasicChiDotCommand<double>;

namespace detail {

// The generic solver (any alpha2): Newton on x = |c| (f(x) = x + nu x^a2 - |w| is convex and
// increasing on x >= 0) started from the upper bound min(|w|, (|w|/nu)^(1/a2)) decreases
// monotonically to the root; a bisection bracket [0, x_hi] guards against rounding. At most 60
// iterations (each one std::pow; bisection alone reaches double's 53 bits, and float's 24, in
// fewer); typically 3-6. The tolerance is 4 eps |w| in the Scalar's own eps. Written as a solve
// that advances one iteration per step() (GenericChiDotSolve on a ChiDotSolveState), so that the solves of several
// joints can be interleaved (NnItsmcJoint::update_lockstep): each is the same sequence of
// operations whether it runs alone or beside others.
// The state of one solve of c + nu sig^a2(c) = w, advanced one iteration at a time by
// GenericChiDotSolve or RationalChiDotSolve (start(), step() until done, result()).
template <class Scalar>
struct ChiDotSolveState {
  Scalar w = Scalar(0), nu = Scalar(0), alpha2 = Scalar(0);
  Scalar lo = Scalar(0), hi = Scalar(0), x = Scalar(0), tol = Scalar(0);
  int iterations = 0;
  bool done = true;
  bool early = true;  // done in start(): the result is x (c) and hi (|c|^a2)
};

inline constexpr int kMaxChiDotIterations = 60;

// The start both solvers share: st holds w and nu, no iteration yet; a non-finite w (NaN/inf
// propagate to the finiteness check) and w = 0 are settled here (true: done, the result is
// {x, hi}); otherwise (false) the solver's own start follows.
template <class Scalar>
inline bool start_settled(ChiDotSolveState<Scalar>& st, Scalar w, Scalar nu) noexcept {
  st.w = w;
  st.nu = nu;
  st.iterations = 0;
  st.done = true;
  st.early = true;
  if (!std::isfinite(w)) {
    st.x = w;
    st.hi = std::abs(w);
    return true;
  }
  if (std::abs(w) == Scalar(0)) {
    st.x = Scalar(0);
    st.hi = Scalar(0);
    return true;
  }
  return false;
}

// A solve in one go (the single joint's path, NnItsmcJoint::update): Solve's start(), then its
// iterations on locals (the same operations as step() until done), then its result().
template <class Solve, class... Args>
inline auto solve_straight(Args... args) noexcept {
  typename Solve::State st;
  Solve::start(st, args...);
  if (!st.early) {
    auto x = st.x, lo = st.lo, hi = st.hi;
    for (int it = 0; it < kMaxChiDotIterations; ++it)
      if (Solve::iterate(st, x, lo, hi)) break;
    st.x = x;
  }
  return Solve::result(st);
}

template <class Scalar>
struct GenericChiDotSolve {
  using State = ChiDotSolveState<Scalar>;
  [[gnu::always_inline]] static void start(State& st, Scalar w, Scalar nu, Scalar alpha2) noexcept {
    st.alpha2 = alpha2;
    if (start_settled(st, w, nu)) return;
    const Scalar target = std::abs(w);
    st.lo = Scalar(0);
    st.hi = std::min(target, std::pow(target / nu, Scalar(1) / alpha2));
    st.x = st.hi;
    st.tol = Scalar(4) * std::numeric_limits<Scalar>::epsilon() * target;
    st.early = false;
    st.done = false;
  }
  // One iteration on x in its bracket [lo, hi] (st's w, nu, alpha2 and tol): true when x is the
  // root (x left as it is), else x moves to the next iterate.
  static bool iterate(const State& st, Scalar& x, Scalar& lo, Scalar& hi) noexcept {
    const Scalar target = std::abs(st.w);
    const Scalar xa1 = std::pow(x, st.alpha2 - Scalar(1));
    const Scalar f = x + st.nu * xa1 * x - target;
    if (std::abs(f) <= st.tol) return true;
    if (f > Scalar(0))
      hi = x;
    else
      lo = x;
    const Scalar df = Scalar(1) + st.nu * st.alpha2 * xa1;
    Scalar next = x - f / df;
    if (!(next > lo && next < hi)) next = Scalar(0.5) * (lo + hi);  // Newton left the bracket: bisect
    if (next == x) return true;
    x = next;
    return false;
  }
  // One iteration (not done only).
  static void step(State& st) noexcept {
    if (iterate(st, st.x, st.lo, st.hi) || ++st.iterations == kMaxChiDotIterations) st.done = true;
  }
  // The root and |c|^a2 (once done).
  static BasicChiDotCommand<Scalar> result(const State& st) noexcept {
    if (st.early) return {st.x, st.hi};
    return {std::copysign(st.x, st.w), std::pow(st.x, st.alpha2)};
  }
};

template <LawScalar Scalar>
inline BasicChiDotCommand<Scalar> solve_chi_dot_command_generic(Scalar w, Same<Scalar> nu,
                                                                Same<Scalar> alpha2) noexcept {
  return solve_straight<GenericChiDotSolve<Scalar>>(w, nu, alpha2);
}

// Coefficients of the root z = 1 + a e + b e^2 + c e^3 + O(e^4) of z^n (1 + e z^(m-n)) = 1
// (computed in double, rounded once to the Scalar).
template <class Scalar>
struct RootSeries {
  Scalar a, b, c;
};
template <LawScalar Scalar>
constexpr RootSeries<Scalar> root_series(int n, int m) noexcept {
  const double dn = n, dm = m;
  return {static_cast<Scalar>(-1.0 / dn), static_cast<Scalar>((2.0 * dm - dn + 1.0) / (2.0 * dn * dn)),
          static_cast<Scalar>(-(3.0 * dm - 2.0 * dn + 1.0) * (3.0 * dm - dn + 1.0) / (6.0 * dn * dn * dn))};
}

template <int N, class Scalar>
inline Scalar nth_root(Scalar t) noexcept {
  static_assert(N == 2 || N == 3);
  if constexpr (N == 2)
    return std::sqrt(t);
  else
    return fast_cbrt(t);
}

// alpha2 = M/N (N = 2 or 3): with y = |c|^(1/N), the equation is the polynomial
//   g(y) = y^N + nu y^M - |w| = 0,
// convex and increasing on y >= 0, so Newton needs no std::pow. It starts from a series
// expansion of the root, accurate to O(e^4): in e_a = nu y_a^(M-N), y_a = |w|^(1/N), when the
// linear term dominates (e_a <= 1/4), else in e_b = 1/(nu y_b^(M-N)), y_b = (|w|/nu)^(1/M)
// (one std::pow), when the nu term does (e_b <= 1/4), else (in between) from min(y_a, y_b).
// 0-2 Newton steps are typical (paper_no_fault: 0.7 on average; in between: 4-5). Bracket
// [0, min(y_a, y_b)] and bisection as in the generic solver; at most 60 iterations. Converges
// to |g| <= 8 eps |w| (4 eps in the generic solver, whose f has fewer roundings), eps the
// Scalar's. The series limit 1/4 is about the start's quality (0.25^4 ~ 0.4 %), not about the
// precision, and is the same for float; the negligible-nu threshold is in precision.hpp.
// Step-wise (RationalChiDotSolve) as the generic solver is.
template <int N, int M, class Scalar>
struct RationalChiDotSolve {
  static_assert(N < M && M < 2 * N);
  using Power = BasicFixedPower<Scalar>;
  using State = ChiDotSolveState<Scalar>;

  // st.x holds y = |c|^(1/N) while iterating.
  [[gnu::always_inline]] static void start(State& st, Scalar w, Scalar nu) noexcept {
    if (start_settled(st, w, nu)) return;
    const Scalar t = std::abs(w);
    constexpr Scalar kEps = std::numeric_limits<Scalar>::epsilon();
    constexpr Scalar kSeriesLimit = Scalar(0.25);
    constexpr RootSeries<Scalar> linear = root_series<Scalar>(N, M), power = root_series<Scalar>(M, N);
    const Scalar ya = nth_root<N>(t);
    const Scalar e_a = nu * Power::whole_power(ya, M - N);  // nu |c|^(a2-1) at c = |w|
    // The nu term is below half an ulp of |w|: the root is |w| (as the generic solver finds).
    if (e_a <= Precision<Scalar>::kNegligibleNuTerm) {
      st.x = std::copysign(t, w);
      st.hi = t * Power::whole_power(ya, M - N);
      return;
    }
    Scalar hi = ya * (Scalar(1) + Scalar(4) * kEps);  // g(y_a) >= 0 (with a margin for the root's rounding)
    Scalar y;
    if (e_a <= kSeriesLimit) {
      y = ya * (Scalar(1) + e_a * (linear.a + e_a * (linear.b + e_a * linear.c)));
    } else {
      const Scalar ratio = t / nu;  // out of range (huge |w|, huge nu): the two roots separately
      const Scalar yb = ratio >= std::numeric_limits<Scalar>::min() && ratio <= std::numeric_limits<Scalar>::max()
                            ? std::pow(ratio, Scalar(1) / Scalar(M))
                            : std::pow(t, Scalar(1) / Scalar(M)) / std::pow(nu, Scalar(1) / Scalar(M));
      hi = std::min(hi, yb * (Scalar(1) + Scalar(4) * kEps));
      const Scalar e_b = Scalar(1) / (nu * Power::whole_power(yb, M - N));
      y = e_b <= kSeriesLimit ? yb * (Scalar(1) + e_b * (power.a + e_b * (power.b + e_b * power.c))) : hi;
    }
    if (!(y > Scalar(0) && y <= hi)) y = hi;
    st.x = y;
    st.hi = hi;
    st.lo = Scalar(0);
    st.tol = Scalar(8) * kEps * t;
    st.early = false;
    st.done = false;
  }
  // One Newton (or bisection) iteration on y in its bracket [lo, hi] (st's w, nu and tol): true
  // when y is the root (y left as it is), else y moves to the next iterate.
  static bool iterate(const State& st, Scalar& y, Scalar& lo, Scalar& hi) noexcept {
    const Scalar t = std::abs(st.w);
    const Scalar yn = Power::whole_power(y, N);
    const Scalar p = st.nu * Power::whole_power(y, M - N);
    const Scalar g = (yn + yn * p) - t;
    if (std::abs(g) <= st.tol) return true;
    if (g > Scalar(0))
      hi = y;
    else
      lo = y;
    // g'(y) y = N y^N + M nu y^M = y^N (N + M p).
    Scalar next = y - g * y / (yn * (Scalar(N) + Scalar(M) * p));
    if (!(next > lo && next < hi)) next = Scalar(0.5) * (lo + hi);  // Newton left the bracket: bisect
    if (next == y) return true;
    y = next;
    return false;
  }
  // One iteration (not done only).
  static void step(State& st) noexcept {
    if (iterate(st, st.x, st.lo, st.hi) || ++st.iterations == kMaxChiDotIterations) st.done = true;
  }
  // The root and |c|^a2 (once done).
  static BasicChiDotCommand<Scalar> result(const State& st) noexcept {
    if (st.early) return {st.x, st.hi};
    const Scalar yn = Power::whole_power(st.x, N);
    return {std::copysign(yn, st.w), yn * Power::whole_power(st.x, M - N)};
  }
};

template <int N, int M, class Scalar>
inline BasicChiDotCommand<Scalar> solve_chi_dot_command_rational(Scalar w, Scalar nu) noexcept {
  return solve_straight<RationalChiDotSolve<N, M, Scalar>>(w, nu);
}

}  // namespace detail

// Solves c + nu sig^a2(c) = w for c (nu > 0, 1 < a2 < 2): the left side is odd, continuous and
// strictly increasing, so the root is unique, odd in w, and |c| <= min(|w|, (|w|/nu)^(1/a2)).
// alpha2 = 3/2, 4/3 or 5/3 (the default) use detail::solve_chi_dot_command_rational() (no
// std::pow in the iterations), every other alpha2 detail::solve_chi_dot_command_generic(). Both
// allocate nothing and agree to round-off (tests/test_ctl_fast_paths.cpp).
// The solve of solve_chi_dot_command() below, one iteration per step(): start(), step() until
// done(), result(). Several of them can be stepped in turn (NnItsmcJoint::update_lockstep), so
// that their chains of divisions overlap in the processor; each gives the same bits as alone.
template <class Scalar>
class BasicChiDotSolve {
 public:
  void start(Scalar w, Scalar nu, const BasicFixedPower<Scalar>& alpha2) noexcept {
    if (alpha2.denominator() == 3 && alpha2.numerator() == 5) {
      kind_ = Kind::five_thirds;
      detail::RationalChiDotSolve<3, 5, Scalar>::start(st_, w, nu);
    } else if (alpha2.denominator() == 3 && alpha2.numerator() == 4) {
      kind_ = Kind::four_thirds;
      detail::RationalChiDotSolve<3, 4, Scalar>::start(st_, w, nu);
    } else if (alpha2.denominator() == 2 && alpha2.numerator() == 3) {
      kind_ = Kind::three_halves;
      detail::RationalChiDotSolve<2, 3, Scalar>::start(st_, w, nu);
    } else {
      kind_ = Kind::generic;
      detail::GenericChiDotSolve<Scalar>::start(st_, w, nu, alpha2.exponent());
    }
  }
  bool done() const noexcept { return st_.done; }
  void step() noexcept {
    switch (kind_) {
      case Kind::five_thirds:
        return detail::RationalChiDotSolve<3, 5, Scalar>::step(st_);
      case Kind::four_thirds:
        return detail::RationalChiDotSolve<3, 4, Scalar>::step(st_);
      case Kind::three_halves:
        return detail::RationalChiDotSolve<2, 3, Scalar>::step(st_);
      case Kind::generic:
        break;
    }
    detail::GenericChiDotSolve<Scalar>::step(st_);
  }
  BasicChiDotCommand<Scalar> result() const noexcept {
    switch (kind_) {
      case Kind::five_thirds:
        return detail::RationalChiDotSolve<3, 5, Scalar>::result(st_);
      case Kind::four_thirds:
        return detail::RationalChiDotSolve<3, 4, Scalar>::result(st_);
      case Kind::three_halves:
        return detail::RationalChiDotSolve<2, 3, Scalar>::result(st_);
      case Kind::generic:
        break;
    }
    return detail::GenericChiDotSolve<Scalar>::result(st_);
  }

 private:
  enum class Kind { generic, five_thirds, four_thirds, three_halves };
  Kind kind_ = Kind::generic;
  detail::ChiDotSolveState<Scalar> st_;
};

template <LawScalar Scalar>
inline BasicChiDotCommand<Scalar> solve_chi_dot_command(Scalar w, Same<Scalar> nu,
                                                        const Same<BasicFixedPower<Scalar>>& alpha2) noexcept {
  if (alpha2.denominator() == 3 && alpha2.numerator() == 5) return detail::solve_chi_dot_command_rational<3, 5>(w, nu);
  if (alpha2.denominator() == 3 && alpha2.numerator() == 4) return detail::solve_chi_dot_command_rational<3, 4>(w, nu);
  if (alpha2.denominator() == 2 && alpha2.numerator() == 3) return detail::solve_chi_dot_command_rational<2, 3>(w, nu);
  return detail::solve_chi_dot_command_generic(w, nu, alpha2.exponent());
}
template <LawScalar Scalar>
inline Scalar solve_chi_dot_command(Scalar w, Same<Scalar> nu, Same<Scalar> alpha2) noexcept {
  return solve_chi_dot_command(w, nu, BasicFixedPower<Scalar>(alpha2)).c;
}

// ---- Neural estimates (Eq. 11-15, 20-24) -----------------------------------------------------

// Eq. (12) F_hat = W_f^T Phi_f(q, dq); Eq. (15) p_hat = W_p^T Phi_p(|s|); Eq. (23)
// Gamma_hat = W_Gamma^T Phi_Gamma(q_d, dq_d): all are rbf_output() of an AdaptiveRbfEstimator.
//
// Adaptive laws, as rates (Eq. 29-31):
template <class Scalar>
using BasicRbfVector = Eigen::Matrix<Scalar, kRbfNodes, 1>;
using RbfVector = BasicRbfVector<double>;

// Eq. (29): W_f_dot = xi_f s Phi_f(q, dq).
template <LawScalar Scalar>
inline BasicRbfVector<Scalar> weight_rate_f_eq29(Scalar xi_f, Same<Scalar> s,
                                                 const Same<BasicRbfVector<Scalar>>& phi_f) noexcept {
  return xi_f * s * phi_f;
}
// Eq. (30): W_p_dot = xi_p |s| Phi_p(|s|).
template <LawScalar Scalar>
inline BasicRbfVector<Scalar> weight_rate_p_eq30(Scalar xi_p, Same<Scalar> s,
                                                 const Same<BasicRbfVector<Scalar>>& phi_p) noexcept {
  return xi_p * std::abs(s) * phi_p;
}
// Eq. (31): W_Gamma_dot = xi_Gamma B s Phi_Gamma(q_d, dq_d).
template <LawScalar Scalar>
inline BasicRbfVector<Scalar> weight_rate_gamma_eq31(Scalar xi_gamma, Same<Scalar> B, Same<Scalar> s,
                                                     const Same<BasicRbfVector<Scalar>>& phi_gamma) noexcept {
  return xi_gamma * B * s * phi_gamma;
}
// Eq. (32): eps_hat_dot = Psi |s|.
template <LawScalar Scalar>
inline Scalar switching_bound_rate_eq32(Scalar psi, Same<Scalar> s) noexcept {
  return psi * std::abs(s);
}

// Decision (d): an optional sigma-modification (rate - leakage * estimate) and an optional
// projection onto [-bound, bound], applied after the Euler step. leakage = 0 and bound = inf
// give the paper's literal law.
template <LawScalar Scalar>
inline Scalar euler_step_with_leakage(Scalar estimate, Same<Scalar> rate, Same<Scalar> leakage, Same<Scalar> bound,
                                      Same<Scalar> dt) noexcept {
  const Scalar next = estimate + dt * (rate - leakage * estimate);
  return std::clamp(next, -bound, bound);
}

// An RBF network with adaptive output weights (starting at 0). estimate() evaluates Phi at x,
// keeps it for the adaptation step, and returns W^T Phi.
template <int Inputs, class Scalar = double>
class AdaptiveRbfEstimator {
 public:
  using Basis = RbfBasis<Inputs, kRbfNodes, Scalar>;
  using Vector = BasicRbfVector<Scalar>;
  AdaptiveRbfEstimator() noexcept { reset(); }  // basis() to be set up with init()
  explicit AdaptiveRbfEstimator(const Basis& basis) : basis_(basis) { reset(); }

  // The basis of Eq. (5) over the diagonal layout (RbfBasis::init_diagonal); false for a bad one.
  bool init_diagonal(Scalar lo, Scalar hi, Scalar width) noexcept {
    reset();
    return basis_.init_diagonal(lo, hi, width);
  }
  void reset() noexcept {
    weights_.setZero();
    phi_.setZero();
  }
  Scalar estimate(const typename Basis::Input& x) noexcept {
    basis_.activations(x, phi_);
    return rbf_output<kRbfNodes>(weights_, phi_);
  }
  // One explicit Euler step of W_dot = rate - leakage W, then projection onto [-bound, bound].
  // Without leakage and bound (the paper's law) that is W + dt rate, computed as such (the same
  // numbers: w + dt (rate - 0 w) = w + dt rate, and the clamp to +-inf changes nothing).
  void adapt(const Vector& rate, Scalar leakage, Scalar bound, Scalar dt) noexcept {
    if (leakage == Scalar(0) && bound == std::numeric_limits<Scalar>::infinity()) {
      weights_ += dt * rate;
      return;
    }
    for (int j = 0; j < kRbfNodes; ++j) weights_[j] = euler_step_with_leakage(weights_[j], rate[j], leakage, bound, dt);
  }
  const Vector& activations() const noexcept { return phi_; }
  const Vector& weights() const noexcept { return weights_; }
  const Basis& basis() const noexcept { return basis_; }

 private:
  Basis basis_;
  Vector weights_;
  Vector phi_;
};

// ---- Nonlinear disturbance observer (Eq. 16-19) ----------------------------------------------

// Eq. (17)'s bracket without its final Omega_hat:
//   B tau + p_hat sw(s) - B tau_s/gamma + F_hat - ddq_d + lambda de + mu sig^a1(chi) + nu sig^a2(chi_dot),
// i.e. the model's s_dot (Eq. 16) with the estimates in place of the unknowns. tau (the applied
// torque) is unknown to the controller: decision (c) passes tau_estimate = u + Gamma_hat.
template <LawScalar Scalar>
inline Scalar observer_bracket_eq17(Scalar B, Same<Scalar> tau_estimate, Same<Scalar> p_hat, Same<Scalar> sw_s,
                                    Same<Scalar> tau_s, Same<Scalar> gamma, Same<Scalar> f_hat, Same<Scalar> ddq_d,
                                    Same<Scalar> lambda, Same<Scalar> de, Same<Scalar> mu, Same<Scalar> nu,
                                    const BasicSurfacePowers<Scalar>& pw) noexcept {
  return B * tau_estimate + p_hat * sw_s - B * tau_s / gamma + f_hat - ddq_d + lambda * de + mu * pw.sig_a1_chi +
         nu * pw.sig_a2_chi_dot;
}
template <LawScalar Scalar>
inline Scalar observer_bracket_eq17(Scalar B, Same<Scalar> tau_estimate, Same<Scalar> p_hat, Same<Scalar> sw_s,
                                    Same<Scalar> tau_s, Same<Scalar> gamma, Same<Scalar> f_hat, Same<Scalar> ddq_d,
                                    Same<Scalar> lambda, Same<Scalar> de, Same<Scalar> mu, Same<Scalar> chi,
                                    Same<Scalar> alpha1, Same<Scalar> nu, Same<Scalar> chi_dot,
                                    Same<Scalar> alpha2) noexcept {
  return observer_bracket_eq17(B, tau_estimate, p_hat, sw_s, tau_s, gamma, f_hat, ddq_d, lambda, de, mu, nu,
                               BasicSurfacePowers<Scalar>{sig(chi, alpha1), sig(chi_dot, alpha2)});
}

// Eq. (17): Omega_hat = vartheta + sigma s, vartheta_dot = -sigma (bracket + Omega_hat), so that
// Omega_hat_dot = sigma (Omega - Omega_hat) with ideal weights (Eq. 19).
template <class Scalar>
class BasicDisturbanceObserver {
 public:
  BasicDisturbanceObserver() noexcept = default;  // sigma 0 until constructed with one
  explicit BasicDisturbanceObserver(Scalar sigma) : sigma_(sigma) {}
  // vartheta(0) = -sigma s(0): the estimate starts at Omega_hat(0) = 0 (no prior knowledge).
  void reset(Scalar s0) noexcept { vartheta_ = -sigma_ * s0; }
  // Eq. (17), first line.
  Scalar estimate(Scalar s) const noexcept { return vartheta_ + sigma_ * s; }
  // Eq. (17), second line.
  static Scalar vartheta_rate_eq17(Scalar sigma, Scalar bracket, Scalar omega_hat) noexcept {
    return -sigma * (bracket + omega_hat);
  }
  void advance(Scalar dt, Scalar bracket, Scalar omega_hat) noexcept {
    vartheta_ += dt * vartheta_rate_eq17(sigma_, bracket, omega_hat);
  }
  Scalar vartheta() const noexcept { return vartheta_; }

 private:
  Scalar sigma_ = Scalar(0);
  Scalar vartheta_ = Scalar(0);
};
using DisturbanceObserver = BasicDisturbanceObserver<double>;

// ---- Super-twisting term (Eq. 27) ------------------------------------------------------------

// Eq. (27): u_s = -B^-1 (k1 sig^1/2(s) + xi), xi_dot = k2 sgn(s). This class holds xi and gives
// the acceleration-level term k1 sig^1/2(s) + xi; super_twisting_control_eq27() makes it a torque.
template <class Scalar>
class BasicSuperTwisting {
 public:
  BasicSuperTwisting() noexcept = default;  // k1 = k2 = 0 until constructed with gains
  BasicSuperTwisting(Scalar k1, Scalar k2) : k1_(k1), k2_(k2) {}
  void reset() noexcept { xi_ = Scalar(0); }
  Scalar term(Scalar s) const noexcept { return k1_ * sig_half(s) + xi_; }
  // Eq. (27), second line; sw_s = sgn(s) (or its boundary-layer replacement, decision (e)).
  static Scalar xi_rate_eq27(Scalar k2, Scalar sw_s) noexcept { return k2 * sw_s; }
  void advance(Scalar dt, Scalar sw_s) noexcept { xi_ += dt * xi_rate_eq27(k2_, sw_s); }
  Scalar xi() const noexcept { return xi_; }

 private:
  Scalar k1_ = Scalar(0), k2_ = Scalar(0);
  Scalar xi_ = Scalar(0);
};
using SuperTwisting = BasicSuperTwisting<double>;

// ---- Control law (Eq. 25-27) -----------------------------------------------------------------

// Eq. (27), first line: u_s = -B^-1 (k1 sig^1/2(s) + xi), with twisting = k1 sig^1/2(s) + xi.
template <LawScalar Scalar>
inline Scalar super_twisting_control_eq27(Scalar B, Same<Scalar> twisting) noexcept {
  return -twisting / B;
}

// Eq. (26) as printed, with decision (b) (B Gamma_hat and eps_hat sw(s) in the bracket) and
// chi_dot := c (decision (a)):
//   u_n = -B^-1 ( p_hat sw(s) - B tau_s/gamma + F_hat - ddq_d + lambda de + mu sig^a1(chi)
//                 + nu sig^a2(c) + Omega_hat + B Gamma_hat + eps_hat sw(s) ).
// The controller uses the equivalent closed form control_law_eq25(); this literal form exists
// so that a test can check the two agree.
template <LawScalar Scalar>
inline Scalar nominal_control_eq26(Scalar B, Same<Scalar> p_hat, Same<Scalar> sw_s, Same<Scalar> tau_s,
                                   Same<Scalar> gamma, Same<Scalar> f_hat, Same<Scalar> ddq_d, Same<Scalar> lambda,
                                   Same<Scalar> de, Same<Scalar> mu, Same<Scalar> chi, Same<Scalar> alpha1,
                                   Same<Scalar> nu, Same<Scalar> chi_dot, Same<Scalar> alpha2, Same<Scalar> omega_hat,
                                   Same<Scalar> gamma_hat, Same<Scalar> eps_hat) noexcept {
  return -(p_hat * sw_s - B * tau_s / gamma + f_hat - ddq_d + lambda * de + mu * sig(chi, alpha1) +
           nu * sig(chi_dot, alpha2) + omega_hat + B * gamma_hat + eps_hat * sw_s) /
         B;
}

// Eq. (25) u = u_n + u_s, in closed form, `loop_resolution: full`: substituting
// c + nu sig^a2(c) = w (decision (a)) into Eq. (26) + (27) cancels the mu, nu, p_hat, eps_hat and
// super-twisting terms (they are all in c), leaving
//   u = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat).
template <LawScalar Scalar>
inline Scalar control_law_eq25(Scalar B, Same<Scalar> tau_s, Same<Scalar> gamma, Same<Scalar> gamma_hat,
                               Same<Scalar> ddq_d, Same<Scalar> lambda, Same<Scalar> de, Same<Scalar> chi_dot_cmd,
                               Same<Scalar> f_hat, Same<Scalar> omega_hat) noexcept {
  return tau_s / gamma - gamma_hat + (ddq_d - lambda * de + chi_dot_cmd - f_hat - omega_hat) / B;
}

// Eq. (25) u = u_n + u_s, in closed form, `loop_resolution: manifold` (the default): with
// c + nu sig^a2(c) = -mu sig^a1(chi), Eq. (26) + (27) term by term give
//   u = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat - robust),
// robust = (p_hat + eps_hat) sw(s) + k1 sig^1/2(s) + xi, the switching and super-twisting terms
// acting on the acceleration additively (decision (a), docs/controllers.md).
template <LawScalar Scalar>
inline Scalar control_law_eq25_manifold(Scalar B, Same<Scalar> tau_s, Same<Scalar> gamma, Same<Scalar> gamma_hat,
                                        Same<Scalar> ddq_d, Same<Scalar> lambda, Same<Scalar> de,
                                        Same<Scalar> chi_dot_cmd, Same<Scalar> f_hat, Same<Scalar> omega_hat,
                                        Same<Scalar> robust) noexcept {
  return control_law_eq25(B, tau_s, gamma, gamma_hat, ddq_d, lambda, de, chi_dot_cmd, f_hat, omega_hat) - robust / B;
}

}  // namespace mrm::itsmc
