// The laws in single precision (the Cortex-M4F's float, docs/embedded.md) on the host: the
// float values of the precision-dependent constants (precision.hpp) do their job, float's
// fast paths agree with its literal formulas, the float laws follow the double ones, and init()
// reports what float cannot represent. (The firmware's own float results against the host's
// double, through the emulator, are measured by the replay: docs/embedded.md.)
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/nn_itsmc_parts.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/controllers/rbf_network.hpp"
#include "mrm/controllers/sliding_math.hpp"

using namespace mrm;

namespace {

float rel_diff(float a, float b) {
  if (a == b) return 0.0f;
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

// Signals of one joint along the benchmark's reference with a small oscillating error.
template <class Scalar>
BasicJointSignals<Scalar> signals_at(int k, double error_scale) {
  const double t = k * 1e-4;
  BasicJointSignals<double> s;
  s.t = t;
  s.q_ref = 0.6 * std::sin(1.5 * t) + 0.5 * std::sin(0.5 * t);
  s.dq_ref = 0.9 * std::cos(1.5 * t) + 0.25 * std::cos(0.5 * t);
  s.ddq_ref = -1.35 * std::sin(1.5 * t) - 0.125 * std::sin(0.5 * t);
  s.q = s.q_ref + error_scale * 1e-3 * std::sin(70.0 * t);
  s.dq = s.dq_ref + error_scale * 1e-2 * std::cos(70.0 * t);
  s.tau_s = 2.0 + 0.5 * std::sin(3.0 * t);
  BasicJointSignals<Scalar> r;
  r.t = static_cast<Scalar>(s.t);
  r.q = static_cast<Scalar>(s.q);
  r.dq = static_cast<Scalar>(s.dq);
  r.tau_s = static_cast<Scalar>(s.tau_s);
  r.q_ref = static_cast<Scalar>(s.q_ref);
  r.dq_ref = static_cast<Scalar>(s.dq_ref);
  r.ddq_ref = static_cast<Scalar>(s.ddq_ref);
  return r;
}

// Runs a law in float and in double on the same signals (open loop: no plant amplifies the
// difference) and returns max |u_float - u_double| / max |u_double|.
template <template <class> class Law, class Init>
double float_against_double(Init init, int steps) {
  Law<float> f;
  Law<double> d;
  EXPECT_FALSE(init(f));
  EXPECT_FALSE(init(d));
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < steps; ++k) {
    const auto sf = signals_at<float>(k, 1.0);
    const auto sd = signals_at<double>(k, 1.0);
    if (k == 0) {
      f.reset(sf);
      d.reset(sd);
    }
    float uf = 0.0f;
    double ud = 0.0;
    EXPECT_EQ(f.update(sf, 1e-4f, uf), ControlStatus::ok);
    EXPECT_EQ(d.update(sd, 1e-4, ud), ControlStatus::ok);
    worst = std::max(worst, std::abs(static_cast<double>(uf) - ud));
    scale = std::max(scale, std::abs(ud));
  }
  return worst / scale;
}

}  // namespace

TEST(CtlFloat, FastCbrtIsWithinOneUlpOfTheCubeRoot) {
  std::mt19937 rng(7);
  float worst = 0.0f;
  for (int i = 0; i < 2000000; ++i) {
    const std::uint32_t exponent = static_cast<std::uint32_t>(127 + rng() % 240 - 120);
    const float x = std::bit_cast<float>(static_cast<std::uint32_t>((rng() & 0x807FFFFFu) | (exponent << 23)));
    const double exact = std::cbrt(static_cast<double>(x));  // double: exact to 2^-53, far below float's ulp
    const float r = static_cast<float>(exact);
    const float ulp = std::abs(std::nextafter(r, std::numeric_limits<float>::infinity()) - r);
    const float err = static_cast<float>(std::abs(static_cast<double>(fast_cbrt(x)) - exact)) / ulp;
    if (std::abs(x) >= 0x1p-100f && std::abs(x) <= 0x1p100f) {
      worst = std::max(worst, err);
      ASSERT_LE(err, 1.0f) << "x = " << x;
    } else {
      ASSERT_EQ(fast_cbrt(x), std::cbrt(x)) << "x = " << x;  // outside its range: std::cbrt
    }
  }
  EXPECT_GT(worst, 0.0f);
  EXPECT_EQ(fast_cbrt(27.0f), 3.0f);
  EXPECT_EQ(fast_cbrt(-8.0f), -2.0f);
}

TEST(CtlFloat, FixedPowerFindsTheExponentsOfDoubleGainsRoundedToFloat) {
  // The gains are double (a file's, an exported config's) and rounded once to float at init():
  // the special exponents must still be found there.
  for (double a : {0.5, 1.0, 1.5, 3.0, 5.0 / 3.0, 4.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0, 7.0 / 3.0}) {
    const BasicFixedPower<float> p(static_cast<float>(a));
    const FixedPower d(a);
    EXPECT_EQ(p.numerator(), d.numerator()) << a;
    EXPECT_EQ(p.denominator(), d.denominator()) << a;
  }
  EXPECT_EQ(BasicFixedPower<float>(1.4f).denominator(), 0);
}

TEST(CtlFloat, RbfRecurrenceEqualsEq5WithinFloatRoundOff) {
  const auto basis = RbfBasis<2, kRbfNodes, float>::diagonal(-2.0f, 2.0f, 3.0f);
  ASSERT_TRUE(basis.uses_recurrence());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> U(-8.0f, 8.0f);
  float worst = 0.0f;
  for (int i = 0; i < 200000; ++i) {
    const Eigen::Vector2f x(U(rng), U(rng));
    Eigen::Matrix<float, kRbfNodes, 1> fast, direct;
    basis.activations(x, fast);
    basis.activations_direct(x, direct);
    for (int j = 0; j < kRbfNodes; ++j) {
      const float d = rel_diff(fast[j], direct[j]);
      worst = std::max(worst, d);
      // |exponent| x eps_float of both forms (precision.hpp): <= 40 x 6e-8, with margin.
      ASSERT_LE(d, 1e-5f) << x.transpose() << " node " << j;
    }
  }
  EXPECT_GT(worst, 0.0f);
}

TEST(CtlFloat, PolynomialSolverEqualsGenericSolverInFloat) {
  for (float a2 : {5.0f / 3.0f, 4.0f / 3.0f, 1.5f}) {
    const BasicFixedPower<float> p(a2);
    ASSERT_NE(p.denominator(), 0);
    for (float nu : {0.01f, 3.0f, 1e3f}) {
      for (float lw = -30.0f; lw <= 30.0f; lw += 0.05f) {
        const float w = std::pow(10.0f, lw);
        const auto fast = itsmc::solve_chi_dot_command(w, nu, p);
        const auto ref = itsmc::detail::solve_chi_dot_command_generic(w, nu, a2);
        ASSERT_LE(rel_diff(fast.c, ref.c), 2e-6f * (1.0f + std::abs(a2 * std::log(ref.c))))
            << "a2=" << a2 << " nu=" << nu << " w=" << w;
        ASSERT_EQ(itsmc::solve_chi_dot_command(-w, nu, p).c, -fast.c);
      }
    }
  }
}

TEST(CtlFloat, TheFloatLawsFollowTheDoubleLaws) {
  // 2 s of signals. The float laws start from signals rounded to float: e = q - q_ref cancels
  // about three digits (an error of 1e-3 rad on q of ~1 rad), so float's 6e-8 rad on q is ~1e-4
  // of e, which the sliding gains pass on; nn_itsmc's states (the integral of Eq. 9, the
  // weights) also accumulate round-off. The bounds are far above float's eps and catch a law
  // that computes something else.
  const int steps = 20000;
  EXPECT_LT(float_against_double<NnItsmcJoint>([](auto& c) { return c.init(NnItsmcGains{}, NnItsmcOptions{}); }, steps),
            2e-3);
  EXPECT_LT(float_against_double<NnItsmcJoint>([](auto& c) { return c.init(NnItsmcGains::paper(), NnItsmcOptions{}); },
                                               steps),
            2e-3);
  EXPECT_LT(
      float_against_double<PidSmcJoint>([](auto& c) { return c.init(PidSmcGains{}, Switching::saturation); }, steps),
      1e-3);
  EXPECT_LT(
      float_against_double<NftsmcJoint>([](auto& c) { return c.init(NftsmcGains{}, Switching::saturation); }, steps),
      1e-3);
  EXPECT_LT(float_against_double<PdJtfJoint>([](auto& c) { return c.init(PdJtfGains{}); }, steps), 1e-5);
}

TEST(CtlFloat, InitReportsGainsThatFloatCannotRepresent) {
  NnItsmcGains g;
  g.rotor_inertia = 1e-50;  // valid in double, 0 in float
  ASSERT_FALSE(g.validate());
  NnItsmcJoint<float> f;
  const GainCheck c = f.init(g, NnItsmcOptions{});
  ASSERT_TRUE(c);
  EXPECT_EQ(std::string(c.gain), "rotor_inertia");
  NnItsmcJoint<double> d;
  EXPECT_FALSE(d.init(g, NnItsmcOptions{}));  // double represents it

  PidSmcGains p;
  p.kp = 1e300;  // finite in double, inf in float
  PidSmcJoint<float> pf;
  const GainCheck cp = pf.init(p, Switching::sign);
  ASSERT_TRUE(cp);
  EXPECT_EQ(std::string(cp.gain), "kp");

  // A gain the double check rejects is reported the same way in both precisions.
  NftsmcGains n;
  n.p = 7.0;  // p/q = 7/3 > 2
  NftsmcJoint<float> nf;
  const GainCheck cn = nf.init(n, Switching::sign);
  ASSERT_TRUE(cn);
  EXPECT_EQ(std::string(cn.gain), "p");
  EXPECT_EQ(std::string(cn.expected), n.validate().expected);
}
