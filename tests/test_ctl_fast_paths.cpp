// The fast paths of the controllers against the literal formulas they replace:
//   fast_cbrt() and FixedPower (sliding_math.hpp) against cbrtl / std::pow,
//   the RBF recurrence (rbf_network.hpp) against Eq. 5 term by term,
//   the polynomial c-equation solver (nn_itsmc_parts.hpp) against the generic std::pow solver,
//   NftsmcLaw (nftsmc.hpp) against nftsmc_surface() / nftsmc_error_acceleration(),
// and the assembled controllers against the same controllers forced onto the generic paths.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "mrm/controllers/jtf_model.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/nn_itsmc_parts.hpp"
#include "mrm/controllers/rbf_network.hpp"
#include "mrm/controllers/sliding_math.hpp"

using namespace mrm;
using namespace mrm::itsmc;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

// |a - b| relative to the larger magnitude (0 when both are equal, including both infinite).
double rel_diff(double a, double b) {
  if (a == b) return 0.0;
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

// Same value, or both NaN; for 0 the sign must match too.
bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return a == b && std::signbit(a) == std::signbit(b);
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

// Log-uniform magnitudes over [10^lo, 10^hi], random sign.
double random_signed(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> L(lo, hi);
  const double m = std::pow(10.0, L(rng));
  return (rng() & 1) ? -m : m;
}

}  // namespace

// ---- fast_cbrt -------------------------------------------------------------------------------

TEST(CtlFastPaths, FastCbrtIsWithinOneUlpOfTheExactCubeRoot) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    // Every mantissa, exponents over the whole range of the fast path and beyond.
    const std::uint64_t exponent = 1023 + static_cast<std::uint64_t>(rng() % 2100) - 1050;
    const double x = std::bit_cast<double>((rng() & 0x800FFFFFFFFFFFFFull) | (exponent << 52));
    const long double exact = std::cbrt(static_cast<long double>(x));
    const double r = static_cast<double>(exact);
    const double ulp = std::abs(std::nextafter(r, kInf) - r);
    const double err = static_cast<double>(std::abs(static_cast<long double>(fast_cbrt(x)) - exact)) / ulp;
    if (std::abs(x) >= 0x1p-1000 && std::abs(x) <= 0x1p1000) {
      worst = std::max(worst, err);
      ASSERT_LE(err, 1.0) << "x = " << x;
    } else {
      ASSERT_TRUE(same(fast_cbrt(x), std::cbrt(x))) << "x = " << x;  // outside its range: std::cbrt
    }
  }
  EXPECT_GT(worst, 0.0);
  // Odd, and the special values are std::cbrt's.
  for (double x : {1e-3, 2.0, 27.0, 1e300, 3e-310}) EXPECT_EQ(fast_cbrt(-x), -fast_cbrt(x));
  for (double x : {0.0, -0.0, 5e-324, -1e-310, 0x1p-1001, 0x1p1001, 1e308, kInf, -kInf, kNaN})
    EXPECT_TRUE(same(fast_cbrt(x), std::cbrt(x))) << x;
  EXPECT_EQ(fast_cbrt(27.0), 3.0);
  EXPECT_EQ(fast_cbrt(-8.0), -2.0);
}

// ---- FixedPower ------------------------------------------------------------------------------

TEST(CtlFastPaths, FixedPowerFindsTheSpecialExponents) {
  struct Case {
    double a;
    int num, den;
  } cases[] = {{3.0, 3, 1},
               {1.0, 1, 1},
               {0.5, 1, 2},
               {1.5, 3, 2},
               {5.0 / 3.0, 5, 3},
               {4.0 / 3.0, 4, 3},
               {1.0 / 3.0, 1, 3},
               {2.0 / 3.0, 2, 3},
               {7.0 / 3.0, 7, 3},
               {1.4, 0, 0},
               {1.4 - 1.0, 0, 0},
               {0.0, 0, 0},
               {-1.0, 0, 0},
               {2.0 - 5.0 / 3.0, 0, 0},
               {std::nextafter(5.0 / 3.0, 2.0), 0, 0},
               {kNaN, 0, 0}};
  for (const Case& c : cases) {
    const FixedPower p(c.a);
    EXPECT_EQ(p.numerator(), c.num) << c.a;
    EXPECT_EQ(p.denominator(), c.den) << c.a;
  }
}

TEST(CtlFastPaths, FixedPowerEqualsSigUpToRoundOff) {
  std::mt19937_64 rng(5);
  for (double a : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0 / 3.0, 5.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0, 7.0 / 3.0, 2.5, 1.4, 0.4}) {
    const FixedPower p(a);
    for (int i = 0; i < 20000; ++i) {
      const double x = random_signed(rng, -60.0, 60.0);
      const double ref = sig(x, a);
      // A few ulps, plus (thirds) the exponent's own representation error ~1e-16 |a ln x|.
      ASSERT_LE(rel_diff(p.sig(x), ref), 2e-15 * (1.0 + std::abs(a * std::log(std::abs(x))))) << a << " " << x;
      ASSERT_EQ(p.sig(-x), -p.sig(x));
    }
    for (double x : {0.0, -0.0, kInf, -kInf, kNaN, 1.0, -1.0})
      EXPECT_TRUE(same(p.sig(x), sig(x, a))) << "a = " << a << " x = " << x;
  }
  EXPECT_EQ(FixedPower(3.0).sig(-2.0), -8.0);
  EXPECT_EQ(FixedPower(0.5).sig(-4.0), -2.0);
  EXPECT_EQ(sig_half(-0.25), -0.5);
  EXPECT_TRUE(same(sig_half(-0.0), -0.0));
  EXPECT_TRUE(std::isnan(sig_half(kNaN)));
}

// ---- RBF recurrence (Eq. 5) ------------------------------------------------------------------

namespace {

template <int Inputs>
void expect_recurrence_matches_direct(const RbfBasis<Inputs>& basis, std::mt19937_64& rng, double& worst) {
  using Input = typename RbfBasis<Inputs>::Input;
  typename RbfBasis<Inputs>::Activation fast, direct;
  auto check = [&](const Input& x) {
    basis.activations(x, fast);
    basis.activations_direct(x, direct);
    for (int j = 0; j < kRbfNodes; ++j) {
      if (std::isnan(direct[j])) {
        ASSERT_TRUE(std::isnan(fast[j]));
        continue;
      }
      const double d = rel_diff(fast[j], direct[j]);
      worst = std::max(worst, d);
      ASSERT_LE(d, 1e-13) << "x = " << x.transpose() << " node " << j << ": " << fast[j] << " vs " << direct[j];
    }
  };
  for (int i = 0; i < 50000; ++i) {
    Input x;
    // Mostly near the centres (where the recurrence runs), then far away (the direct formula).
    for (int k = 0; k < Inputs; ++k) x[k] = random_signed(rng, -6.0, i < 40000 ? 1.5 : 3.5);
    check(x);
  }
  for (double v : {0.0, -2.0, 2.0, 1e3, -1e3, 1e5, 1e150, 1e300, kInf, -kInf, kNaN}) {
    Input x = Input::Constant(v);
    check(x);
    x[0] = 0.3;  // mixed: one component large
    check(x);
  }
}

}  // namespace

TEST(CtlFastPaths, RbfRecurrenceEqualsEq5WithinRoundOff) {
  std::mt19937_64 rng(3);
  double worst = 0.0;
  for (const auto& [lo, hi, width] : {std::tuple{-2.0, 2.0, 3.0}, std::tuple{-1.3, 2.7, 0.7},
                                      std::tuple{-50.0, 10.0, 9.0}, std::tuple{0.1, 0.3, 0.05}}) {
    const auto b2 = RbfBasis<2>::diagonal(lo, hi, width);
    const auto b1 = RbfBasis<1>::diagonal(lo, hi, width);
    ASSERT_TRUE(b2.uses_recurrence());
    ASSERT_TRUE(b1.uses_recurrence());
    expect_recurrence_matches_direct(b2, rng, worst);
    expect_recurrence_matches_direct(b1, rng, worst);
  }
  RecordProperty("worst_relative_difference", sci(worst));
  // At a centre the activation is still exactly 1 (node 0 is evaluated as in Eq. 5).
  const auto basis = RbfBasis<2>::diagonal(-2.0, 2.0, 3.0);
  EXPECT_EQ(basis.activations(Eigen::Vector2d(-2.0, -2.0))[0], 1.0);
  EXPECT_NEAR(basis.activations(Eigen::Vector2d(1.0, 1.0))[3], 1.0, 1e-15);
}

TEST(CtlFastPaths, RbfWithOtherCentresUsesEq5Directly) {
  RbfBasis<2>::Centres c;
  c << -2, -1, 0, 1, 2,  //
      -2, -1, 0, 1, 2.5;
  const RbfBasis<2> off_diagonal(c, 3.0);
  EXPECT_FALSE(off_diagonal.uses_recurrence());
  c << -2, -1, 0, 1.5, 2,  //
      -2, -1, 0, 1.5, 2;
  const RbfBasis<2> uneven(c, 3.0);
  EXPECT_FALSE(uneven.uses_recurrence());
  const Eigen::Vector2d x(0.3, -0.7);
  for (const RbfBasis<2>* b : {&off_diagonal, &uneven}) {
    RbfBasis<2>::Activation fast, direct;
    b->activations(x, fast);
    b->activations_direct(x, direct);
    EXPECT_EQ(fast, direct);
  }
}

// ---- The c-equation solver (decision (a)) ----------------------------------------------------

TEST(CtlFastPaths, PolynomialSolverEqualsGenericSolver) {
  for (double a2 : {5.0 / 3.0, 4.0 / 3.0, 1.5}) {
    const FixedPower p(a2);
    ASSERT_NE(p.denominator(), 0);
    for (double nu : {1e-3, 0.01, 3.0, 1e4}) {
      for (double lw = -300.0; lw <= 300.0; lw += 0.05) {
        const double w = std::pow(10.0, lw);
        const ChiDotCommand fast = solve_chi_dot_command(w, nu, p);
        const ChiDotCommand ref = detail::solve_chi_dot_command_generic(w, nu, a2);
        // The polynomial solves with the exact M/N, the generic one with the double nearest to
        // it: they differ by round-off plus ~1e-16 |ln c| (1e-14 only at |w| ~ 1e150).
        ASSERT_LE(rel_diff(fast.c, ref.c), 2e-15 * (1.0 + std::abs(a2 * std::log(ref.c))))
            << "a2=" << a2 << " nu=" << nu << " w=" << w;
        if (w >= 1e-6 && w <= 1e6) {
          ASSERT_LE(rel_diff(fast.c, ref.c), 2e-15) << "a2=" << a2 << " nu=" << nu << " w=" << w;
        }
        // |c|^a2 as std::pow gives it for that c: a few ulps plus the exponent's own
        // representation error ~1e-16 |a2 ln c| (subnormal results: a few subnormal ulps).
        const double pow_ref = std::pow(fast.c, a2);
        ASSERT_LE(std::abs(fast.abs_pow_a2 - pow_ref),
                  2e-15 * (1.0 + std::abs(a2 * std::log(fast.c))) * pow_ref + 1e-322)
            << "a2=" << a2 << " nu=" << nu << " w=" << w;
        // The residual of the equation, as the existing solver test computes it (std::pow).
        ASSERT_LE(std::abs(fast.c + nu * sig(fast.c, a2) - w), 2e-15 * (1.0 + std::abs(a2 * std::log(fast.c))) * w)
            << "a2=" << a2 << " nu=" << nu << " w=" << w;
        const ChiDotCommand neg = solve_chi_dot_command(-w, nu, p);
        ASSERT_EQ(neg.c, -fast.c);
        ASSERT_EQ(neg.abs_pow_a2, fast.abs_pow_a2);
      }
      for (double w : {5e-324, 1e-310, 1e308, std::numeric_limits<double>::max()}) {
        const ChiDotCommand fast = solve_chi_dot_command(w, nu, p);
        if (std::isfinite(w / nu)) {
          const ChiDotCommand ref = detail::solve_chi_dot_command_generic(w, nu, a2);
          EXPECT_LE(rel_diff(fast.c, ref.c), 2e-15 * (1.0 + std::abs(a2 * std::log(ref.c))))
              << "a2=" << a2 << " nu=" << nu << " w=" << w;
        } else {
          // |w|/nu overflows: the generic solver's start (|w|/nu)^(1/a2) is inf and its 60
          // iterations do not reach the root; the root is (|w|/nu)^(1/a2) to 1e-60 here.
          const double root = std::pow(w, 1.0 / a2) / std::pow(nu, 1.0 / a2);
          EXPECT_LE(rel_diff(fast.c, root), 1e-12) << "a2=" << a2 << " nu=" << nu << " w=" << w;
        }
      }
      for (double w : {0.0, -0.0, kInf, -kInf, kNaN}) {
        const ChiDotCommand fast = solve_chi_dot_command(w, nu, p);
        const ChiDotCommand ref = detail::solve_chi_dot_command_generic(w, nu, a2);
        EXPECT_TRUE(same(fast.c, ref.c)) << w;
        EXPECT_TRUE(same(fast.abs_pow_a2, ref.abs_pow_a2)) << w;
        EXPECT_TRUE(same(fast.c, solve_chi_dot_command(w, nu, a2))) << w;
      }
    }
  }
  // Other exponents take the generic solver itself.
  const ChiDotCommand g = solve_chi_dot_command(7.0, 3.0, FixedPower(1.7));
  EXPECT_EQ(g.c, detail::solve_chi_dot_command_generic(7.0, 3.0, 1.7).c);
  EXPECT_EQ(g.abs_pow_a2, std::pow(g.c, 1.7));
}

// ---- NftsmcLaw -------------------------------------------------------------------------------

TEST(CtlFastPaths, NftsmcLawEqualsTheLiteralFormulas) {
  std::mt19937_64 rng(9);
  struct Exponents {
    double p, q, lambda;
  } cases[] = {{5, 3, 7.0 / 5.0}, {5, 3, 1.0}, {4, 3, 1.5}, {3, 2, 2.0}, {7, 5, 7.0 / 5.0}, {9, 5, 1.2}};
  for (const Exponents& x : cases) {
    NftsmcGains g;
    g.p = x.p;
    g.q = x.q;
    g.lambda = x.lambda;
    g.alpha = 0.7;
    ASSERT_FALSE(g.validate());
    const NftsmcLaw law(g);
    auto check = [&](double e, double de) {
      const NftsmcLaw::Terms t = law.evaluate(e, de);
      const double s = nftsmc_surface(g, e, de);
      const double r = g.p / g.q;
      // Scales: the sizes of the terms of each sum (cancellation makes them the right reference).
      const double s_scale = std::abs(e) + std::abs(sig(e, g.lambda)) / g.alpha + std::abs(sig(de, r)) / g.beta;
      const double log_scale = 1.0 + std::abs(std::log(std::abs(e))) + std::abs(std::log(std::abs(de)));
      if (std::isfinite(s)) {
        ASSERT_LE(std::abs(t.s - s), 4e-16 * log_scale * s_scale) << "e=" << e << " de=" << de;
      } else {
        ASSERT_FALSE(std::isfinite(t.s)) << "e=" << e << " de=" << de;
      }
      for (double sw : {-1.0, 0.0, 0.3}) {
        const double a = nftsmc_error_acceleration(g, e, de, sw);
        const double fast = law.error_acceleration(t, sw);
        if (!std::isfinite(a)) {
          ASSERT_FALSE(std::isfinite(fast)) << "e=" << e << " de=" << de;
          continue;
        }
        const double a_scale = std::abs(a + g.k * sw) + g.k * std::abs(sw);
        ASSERT_LE(std::abs(fast - a), 4e-16 * log_scale * a_scale) << "e=" << e << " de=" << de << " sw=" << sw;
      }
    };
    for (int i = 0; i < 20000; ++i) check(random_signed(rng, -12.0, 3.0), random_signed(rng, -12.0, 3.0));
    for (double e : {0.0, -0.0, 1e-300, -0.2, kInf, kNaN})
      for (double de : {0.0, -0.0, 1e-300, -1e-12, 0.5, -kInf, kNaN}) {
        const NftsmcLaw::Terms t = law.evaluate(e, de);
        const double s = nftsmc_surface(g, e, de), a = nftsmc_error_acceleration(g, e, de, 1.0);
        EXPECT_EQ(std::isfinite(t.s), std::isfinite(s)) << e << " " << de;
        EXPECT_EQ(std::isnan(t.s), std::isnan(s)) << e << " " << de;
        EXPECT_EQ(std::isfinite(law.error_acceleration(t, 1.0)), std::isfinite(a)) << e << " " << de;
        if (std::isfinite(s) && (e == 0.0 || std::abs(e) == 1e-300) && (de == 0.0 || std::abs(de) == 1e-300)) {
          EXPECT_EQ(t.s, s) << e << " " << de;  // at (or next to) 0 both are exact
        }
      }
  }
}

TEST(CtlFastPaths, NftsmcControllerIsTheLiteralLaw) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const NftsmcGains g;
  NftsmcJointController c(g, Switching::saturation);
  const double B = jtf_input_gain(g.rotor_inertia, g.gear_ratio);
  for (int i = 0; i < 5000; ++i) {
    JointSignals in;
    in.q_ref = U(rng);
    in.dq_ref = 2.0 * U(rng);
    in.ddq_ref = 5.0 * U(rng);
    in.q = in.q_ref + 0.1 * U(rng) * std::abs(U(rng));
    in.dq = in.dq_ref + U(rng) * std::abs(U(rng));
    in.tau_s = 3.0 * U(rng);
    if (i == 0) c.reset(in);
    double u = 0.0;
    ASSERT_EQ(c.update(in, 1e-4, u), ControlStatus::ok);
    const double e = in.q - in.q_ref, de = in.dq - in.dq_ref;
    const double s = nftsmc_surface(g, e, de);
    const SwitchingFunction sw{Switching::saturation, g.boundary_layer};
    const double a = in.ddq_ref + nftsmc_error_acceleration(g, e, de, sw(s));
    const double expected = jtf_command(B, in.tau_s, g.gear_ratio, a);
    ASSERT_NEAR(c.diagnostic(0), s, 1e-14 * (1.0 + std::abs(s)));
    ASSERT_NEAR(u, expected, 1e-13 * (1.0 + std::abs(expected)));
  }
}

// ---- The assembled nn_itsmc: fast paths against the generic ones ----------------------------

TEST(CtlFastPaths, NnItsmcMatchesItsGenericPaths) {
  // alpha1 = 3 (the paper's) or 1/2 (the default) and alpha2 = 5/3 take the multiplications, the
  // square root and the polynomial solver; one ulp away from them, std::pow and the generic
  // solver. Fed the same signals (no plant, so no feedback amplifies the differences), the
  // commands agree to round-off.
  const NnItsmcGains presets[] = {NnItsmcGains::paper(), NnItsmcGains{}};
  for (int run = 0; run < 4; ++run) {
    const NnItsmcGains& fast_gains = presets[run / 2];
    const LoopResolution resolution = run % 2 == 0 ? LoopResolution::manifold : LoopResolution::full;
    NnItsmcGains generic_gains = fast_gains;
    generic_gains.alpha1 = std::nextafter(fast_gains.alpha1, 4.0);
    generic_gains.alpha2 = std::nextafter(5.0 / 3.0, 2.0);
    ASSERT_NE(FixedPower(fast_gains.alpha1).denominator(), 0);
    ASSERT_EQ(FixedPower(generic_gains.alpha1).denominator(), 0);
    ASSERT_EQ(FixedPower(generic_gains.alpha2).denominator(), 0);
    NnItsmcOptions options;
    options.loop_resolution = resolution;
    options.switching = Switching::saturation;  // no sgn flip from a 1e-16 difference in s
    NnItsmcJointController fast(fast_gains, options), generic(generic_gains, options);
    double worst = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * 1e-4;
      JointSignals in;
      in.t = t;
      in.q_ref = 0.6 * std::sin(1.5 * t) + 0.5 * std::sin(0.5 * t);
      in.dq_ref = 0.9 * std::cos(1.5 * t) + 0.25 * std::cos(0.5 * t);
      in.ddq_ref = -1.35 * std::sin(1.5 * t) - 0.125 * std::sin(0.5 * t);
      in.q = in.q_ref + 0.05 * std::sin(7.0 * t) * std::exp(-t);
      in.dq = in.dq_ref + 0.8 * std::cos(5.0 * t) * std::exp(-t);
      in.tau_s = 2.0 + 0.5 * std::sin(3.0 * t);
      if (k == 0) {
        fast.reset(in);
        generic.reset(in);
      }
      double uf = 0.0, ug = 0.0;
      ASSERT_EQ(fast.update(in, 1e-4, uf), ControlStatus::ok);
      ASSERT_EQ(generic.update(in, 1e-4, ug), ControlStatus::ok);
      // Relative to |u| + 0.01 N m (u crosses 0, where a relative difference means nothing).
      // The law itself amplifies round-off: u changes by (p_hat + eps_hat)/(boundary_layer B)
      // ~ 250 N m per unit of s, and s = chi + integral cancels, so a 1-ulp difference of the
      // integral (~0.3) moves u by ~1e-14 N m. Measured worst: ~2e-12 (|u| + 0.01).
      worst = std::max(worst, std::abs(uf - ug) / (std::abs(ug) + 0.01));
      ASSERT_NEAR(uf, ug, 1e-11 * (std::abs(ug) + 0.01)) << "k = " << k;
      for (int d = 0; d < fast.diagnostic_count(); ++d)
        ASSERT_NEAR(fast.diagnostic(d), generic.diagnostic(d), 1e-12 * (1.0 + std::abs(generic.diagnostic(d))))
            << fast.diagnostic_name(d) << " k = " << k;
    }
    RecordProperty(std::string(fast_gains.alpha1 == 3.0 ? "paper_" : "default_") +
                       (resolution == LoopResolution::manifold ? "worst_manifold" : "worst_full"),
                   sci(worst));
  }
}
