// Each part of the proposed controller against its equation (paper Eq. 4-32).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mrm/controllers/nn_itsmc_parts.hpp"
#include "mrm/controllers/rbf_network.hpp"
#include "mrm/controllers/sliding_math.hpp"

using namespace mrm;
using namespace mrm::itsmc;

// ---- sgn, sig (Eq. 28 and the fractional powers) ----

TEST(CtlSlidingMath, SgnIsEq28) {
  EXPECT_EQ(sgn(2.5), 1.0);
  EXPECT_EQ(sgn(-1e-300), -1.0);
  EXPECT_EQ(sgn(0.0), 0.0);
  EXPECT_EQ(sgn(-0.0), 0.0);
  EXPECT_TRUE(std::isnan(sgn(std::nan(""))));
}

TEST(CtlSlidingMath, SigIsOddFractionalPower) {
  EXPECT_DOUBLE_EQ(sig(-8.0, 1.0 / 3.0), -2.0);
  EXPECT_DOUBLE_EQ(sig(8.0, 1.0 / 3.0), 2.0);
  EXPECT_DOUBLE_EQ(sig(-4.0, 0.5), -2.0);
  EXPECT_DOUBLE_EQ(sig(-2.0, 3.0), -8.0);
  EXPECT_EQ(sig(0.0, 5.0 / 3.0), 0.0);
  // A plain std::pow of a negative number to a fractional power is NaN; sig never is.
  EXPECT_TRUE(std::isnan(std::pow(-0.3, 5.0 / 3.0)));
  EXPECT_TRUE(std::isfinite(sig(-0.3, 5.0 / 3.0)));
  EXPECT_DOUBLE_EQ(sig(-0.3, 5.0 / 3.0), -sig(0.3, 5.0 / 3.0));
  EXPECT_TRUE(std::isnan(sig(std::nan(""), 0.5)));
}

TEST(CtlSlidingMath, SwitchingFunctions) {
  const SwitchingFunction sign{Switching::sign, 0.1};
  const SwitchingFunction sat{Switching::saturation, 0.1};
  EXPECT_EQ(sign(0.01), 1.0);
  EXPECT_EQ(sign(0.0), 0.0);
  EXPECT_DOUBLE_EQ(sat(0.01), 0.1);
  EXPECT_DOUBLE_EQ(sat(-0.05), -0.5);
  EXPECT_EQ(sat(3.0), 1.0);
  EXPECT_EQ(sat(-3.0), -1.0);
}

// ---- RBF network (Eq. 4-5) ----

TEST(CtlRbf, PaperLayoutCentresAndWidth) {
  const auto basis = RbfBasis<2>::diagonal(-2.0, 2.0, 3.0);
  for (int j = 0; j < 5; ++j) {
    EXPECT_DOUBLE_EQ(basis.centres()(0, j), -2.0 + j);
    EXPECT_DOUBLE_EQ(basis.centres()(1, j), -2.0 + j);
  }
  EXPECT_EQ(basis.width(), 3.0);
}

TEST(CtlRbf, GaussianHasNegativeExponent) {
  const auto basis = RbfBasis<2>::diagonal(-2.0, 2.0, 3.0);
  // At a node's centre its activation is exactly 1 ...
  const auto at_centre = basis.activations(Eigen::Vector2d(1.0, 1.0));
  EXPECT_DOUBLE_EQ(at_centre[3], 1.0);
  // ... every activation is <= 1 and they all vanish far away (the printed Eq. 5, without the
  // minus sign, would give values > 1 growing without bound).
  for (double x : {-30.0, -3.0, 0.3, 2.0, 40.0}) {
    const auto phi = basis.activations(Eigen::Vector2d(x, -0.5 * x));
    for (int j = 0; j < 5; ++j) {
      EXPECT_GT(phi[j], 0.0);
      EXPECT_LE(phi[j], 1.0);
    }
  }
  const auto far = basis.activations(Eigen::Vector2d(50.0, 50.0));
  EXPECT_LT(far.maxCoeff(), 1e-50);
  // A value by hand: x = (0.5, -0.3), node 4 at (1, 1): ||x - c||^2 = 0.25 + 1.69 = 1.94.
  const auto phi = basis.activations(Eigen::Vector2d(0.5, -0.3));
  EXPECT_NEAR(phi[3], std::exp(-1.94 / 18.0), 1e-15);
  EXPECT_NEAR(phi[0], std::exp(-(2.5 * 2.5 + 1.7 * 1.7) / 18.0), 1e-15);
}

TEST(CtlRbf, OneInputNetworkAndOutputEq4) {
  const auto basis = RbfBasis<1>::diagonal(-2.0, 2.0, 3.0);
  const auto phi = basis.activations(Eigen::Matrix<double, 1, 1>(0.0));
  EXPECT_NEAR(phi[0], std::exp(-4.0 / 18.0), 1e-15);
  EXPECT_NEAR(phi[1], std::exp(-1.0 / 18.0), 1e-15);
  EXPECT_DOUBLE_EQ(phi[2], 1.0);
  Eigen::Matrix<double, 5, 1> w;
  w << 1, 2, 3, 4, 5;
  EXPECT_NEAR(rbf_output<5>(w, phi), w.dot(phi), 1e-15);
}

TEST(CtlRbf, RejectsBadWidth) {
  EXPECT_THROW(RbfBasis<2>::diagonal(-2, 2, 0.0), std::invalid_argument);
  EXPECT_THROW(RbfBasis<2>::diagonal(-2, 2, -1.0), std::invalid_argument);
}

// ---- Surface (Eq. 7, 9) ----

TEST(CtlSurface, FilteredErrorEq7) { EXPECT_DOUBLE_EQ(filtered_error_eq7(0.1, -0.3, 10.0), -0.3 + 1.0); }

TEST(CtlSurface, IntegralTerminalSurfaceEq9) {
  IntegralTerminalSurface surface;
  surface.reset();
  EXPECT_EQ(surface.sliding_variable(0.2), 0.2);  // s(0) = chi(0)
  // One Euler step of the integrand mu sig^a1(chi) + nu sig^a2(chi_dot), with negative arguments.
  const double chi = -0.4, chi_dot = -2.0, mu = 10, nu = 3, a1 = 3, a2 = 5.0 / 3.0, dt = 1e-3;
  const double integrand = surface_integrand_eq9(chi, chi_dot, mu, nu, a1, a2);
  EXPECT_NEAR(integrand, 10 * (-0.064) + 3 * -std::pow(2.0, 5.0 / 3.0), 1e-12);
  surface.advance(dt, integrand);
  EXPECT_NEAR(surface.integral(), dt * integrand, 1e-18);
  EXPECT_NEAR(surface.sliding_variable(chi), chi + dt * integrand, 1e-15);
  EXPECT_DOUBLE_EQ(surface_integrand_eq9(-chi, -chi_dot, mu, nu, a1, a2), -integrand);
}

// ---- Decision (a): the c-equation c + nu sig^a2(c) = w ----

TEST(CtlChiDotSolver, ResidualAndOddSymmetry) {
  for (double nu : {0.01, 3.0, 1e4}) {
    for (double a2 : {1.01, 1.5, 5.0 / 3.0, 1.99}) {
      for (double lw = -12.0; lw <= 8.0; lw += 0.25) {
        const double w = std::pow(10.0, lw);
        const double c = solve_chi_dot_command(w, nu, a2);
        const double residual = c + nu * sig(c, a2) - w;
        ASSERT_LE(std::abs(residual), 1e-12 * w) << "nu=" << nu << " a2=" << a2 << " w=" << w;
        ASSERT_GT(c, 0.0);
        ASSERT_LE(c, w);
        ASSERT_EQ(solve_chi_dot_command(-w, nu, a2), -c);  // exactly odd
      }
    }
  }
  EXPECT_EQ(solve_chi_dot_command(0.0, 3.0, 5.0 / 3.0), 0.0);
  EXPECT_TRUE(std::isnan(solve_chi_dot_command(std::nan(""), 3.0, 5.0 / 3.0)));
}

TEST(CtlChiDotSolver, KnownRoot) {
  // nu = 3, a2 = 2 (limit case of the formula): c + 3 c^2 = w has c = (-1 + sqrt(1 + 12 w)) / 6.
  const double w = 7.0;
  EXPECT_NEAR(solve_chi_dot_command(w, 3.0, 2.0 - 1e-15), (-1.0 + std::sqrt(1.0 + 12.0 * w)) / 6.0, 1e-9);
}

TEST(CtlChiDotSolver, DemandCollectsTheDesignedSDot) {
  // w = -mu sig^a1(chi) - (p_hat + eps_hat) sw(s) - twisting
  EXPECT_NEAR(chi_dot_demand(-0.5, 1.0, 2.0, 3.0, 4.0, 10.0, 3.0), 10.0 * 0.125 - 5.0 - 4.0, 1e-15);
}

// ---- Control law (Eq. 25-27) and decision (b) ----

TEST(CtlControlLaw, ClosedFormEqualsLiteralEq26PlusEq27) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double mu = 10, nu = 3, a1 = 3, a2 = 5.0 / 3.0, lambda = 10, k1 = 15, gamma = 101;
  for (int trial = 0; trial < 1000; ++trial) {
    const double B = 1.0 / (3.45e-5 * gamma) * (1.0 + 0.5 * U(rng));
    const double e = 0.2 * U(rng), de = 2.0 * U(rng), chi = filtered_error_eq7(e, de, lambda);
    const double s = chi + 0.5 * U(rng);
    const double sw_s = sgn(s);
    const double p_hat = 5.0 * (1 + U(rng)), eps_hat = 3.0 * (1 + U(rng)), xi = 20.0 * U(rng);
    const double twisting = k1 * sig(s, 0.5) + xi;
    const double f_hat = 30.0 * U(rng), omega_hat = 80.0 * U(rng), gamma_hat = 0.3 * U(rng);
    const double tau_s = 10.0 * U(rng), ddq_d = 3.0 * U(rng);
    const double c = solve_chi_dot_command(chi_dot_demand(chi, sw_s, p_hat, eps_hat, twisting, mu, a1), nu, a2);
    const double literal = nominal_control_eq26(B, p_hat, sw_s, tau_s, gamma, f_hat, ddq_d, lambda, de, mu, chi, a1, nu,
                                                c, a2, omega_hat, gamma_hat, eps_hat) +
                           super_twisting_control_eq27(B, twisting);
    const double closed = control_law_eq25(B, tau_s, gamma, gamma_hat, ddq_d, lambda, de, c, f_hat, omega_hat);
    const double scale = (std::abs(tau_s / gamma) + std::abs(gamma_hat) +
                          (std::abs(ddq_d) + lambda * std::abs(de) + std::abs(f_hat) + std::abs(omega_hat) +
                           mu * std::abs(sig(chi, a1)) + p_hat + eps_hat + std::abs(twisting)) /
                              B);
    ASSERT_NEAR(literal, closed, 1e-13 * scale) << "trial " << trial;
  }
}

TEST(CtlControlLaw, DecisionB_GammaHatIsATorqueAndEpsHatSwitches) {
  // Gamma_hat enters u one-for-one (N m), whatever B is.
  for (double B : {100.0, 287.0, 1e4}) {
    const double u0 = control_law_eq25(B, 1.0, 101, 0.0, 0.5, 10, 0.1, 0.2, 0.3, 0.4);
    const double u1 = control_law_eq25(B, 1.0, 101, 0.25, 0.5, 10, 0.1, 0.2, 0.3, 0.4);
    EXPECT_NEAR(u1 - u0, -0.25, 1e-15);
  }
  // eps_hat enters the bracket of Eq. 26 as eps_hat sw(s): its sign follows s.
  const double B = 287.0, eps = 2.0;
  auto un = [&](double sw_s, double eps_hat) {
    return nominal_control_eq26(B, 0, sw_s, 0, 101, 0, 0, 10, 0, 10, 0, 3, 3, 0, 5.0 / 3.0, 0, 0, eps_hat);
  };
  EXPECT_NEAR(un(1.0, eps) - un(1.0, 0.0), -eps / B, 1e-15);
  EXPECT_NEAR(un(-1.0, eps) - un(-1.0, 0.0), eps / B, 1e-15);
  EXPECT_EQ(un(0.0, eps), un(0.0, 0.0));
}

// ---- Adaptive laws (Eq. 29-32), one Euler step each ----

TEST(CtlAdaptiveLaws, WeightFStepEq29) {
  AdaptiveRbfEstimator<2> net(RbfBasis<2>::diagonal(-2, 2, 3));
  EXPECT_EQ(net.estimate(Eigen::Vector2d(0.3, -1.2)), 0.0);  // weights start at 0
  const RbfVector phi = net.activations();
  const double xi_f = 0.003, s = -0.7, dt = 1e-4;
  net.adapt(weight_rate_f_eq29(xi_f, s, phi), 0.0, INFINITY, dt);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(net.weights()[j], dt * xi_f * s * phi[j], 1e-20);
  EXPECT_NEAR(net.estimate(Eigen::Vector2d(0.3, -1.2)), dt * xi_f * s * phi.squaredNorm(), 1e-20);
}

TEST(CtlAdaptiveLaws, WeightPStepEq30GrowsForEitherSign) {
  AdaptiveRbfEstimator<1> net(RbfBasis<1>::diagonal(-2, 2, 3));
  const double s = -0.05, xi_p = 500, dt = 1e-4;
  net.estimate(Eigen::Matrix<double, 1, 1>(std::abs(s)));
  const RbfVector phi = net.activations();
  net.adapt(weight_rate_p_eq30(xi_p, s, phi), 0.0, INFINITY, dt);
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(net.weights()[j], dt * xi_p * 0.05 * phi[j], 1e-18);
    EXPECT_GT(net.weights()[j], 0.0);
  }
}

TEST(CtlAdaptiveLaws, WeightGammaStepEq31) {
  AdaptiveRbfEstimator<2> net(RbfBasis<2>::diagonal(-2, 2, 3));
  net.estimate(Eigen::Vector2d(0.5, 0.9));
  const RbfVector phi = net.activations();
  const double xi_g = 0.003, B = 287.0, s = 0.02, dt = 1e-4;
  net.adapt(weight_rate_gamma_eq31(xi_g, B, s, phi), 0.0, INFINITY, dt);
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(net.weights()[j], dt * xi_g * B * s * phi[j], 1e-18);
}

TEST(CtlAdaptiveLaws, SwitchingBoundStepEq32) {
  EXPECT_DOUBLE_EQ(switching_bound_rate_eq32(100.0, -0.03), 3.0);
  EXPECT_NEAR(euler_step_with_leakage(1.0, switching_bound_rate_eq32(100.0, -0.03), 0.0, INFINITY, 1e-3), 1.003, 1e-15);
}

TEST(CtlAdaptiveLaws, DecisionD_LeakageAndProjection) {
  // sigma-modification: with no excitation the estimate decays at the leakage rate ...
  EXPECT_NEAR(euler_step_with_leakage(2.0, 0.0, 0.5, INFINITY, 0.01), 2.0 * (1 - 0.005), 1e-15);
  // ... and under constant excitation r it settles at r / leakage instead of growing forever.
  double x = 0.0;
  for (int k = 0; k < 200000; ++k) x = euler_step_with_leakage(x, 3.0, 0.5, INFINITY, 1e-3);
  EXPECT_NEAR(x, 6.0, 1e-6);
  // Projection onto [-bound, bound].
  EXPECT_EQ(euler_step_with_leakage(0.99, 100.0, 0.0, 1.0, 1e-3), 1.0);
  EXPECT_EQ(euler_step_with_leakage(-0.99, -100.0, 0.0, 1.0, 1e-3), -1.0);
}

// ---- Observer (Eq. 17) and decision (c) ----

TEST(CtlObserver, StartsAtZeroAndStepsEq17) {
  DisturbanceObserver obs(15.0);
  obs.reset(0.4);
  EXPECT_DOUBLE_EQ(obs.estimate(0.4), 0.0);  // Omega_hat(0) = 0
  const double bracket = 3.0, omega_hat = obs.estimate(0.5), dt = 1e-4;
  const double before = obs.vartheta();
  obs.advance(dt, bracket, omega_hat);
  EXPECT_NEAR(obs.vartheta() - before, -dt * 15.0 * (bracket + omega_hat), 1e-15);
  EXPECT_NEAR(obs.estimate(0.5), obs.vartheta() + 15.0 * 0.5, 1e-15);
}

TEST(CtlObserver, DecisionC_BracketWithOwnCommandCancelsTheSurfaceTerms) {
  // With tau = u + Gamma_hat (the controller's own command plus its saturation estimate), the
  // bracket of Eq. 17 plus Omega_hat reduces to -(eps_hat sw(s) + k1 sig^1/2(s) + xi): the mu and nu sig^a2 terms
  // cancel exactly, so the observer integrates only the mismatch of s_dot from its design.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double mu = 10, nu = 3, a1 = 3, a2 = 5.0 / 3.0, lambda = 10, gamma = 101, B = 1.0 / (3.45e-5 * gamma);
  for (int trial = 0; trial < 200; ++trial) {
    const double de = U(rng), chi = de + lambda * 0.1 * U(rng), s = chi + 0.1 * U(rng), sw_s = sgn(s);
    const double p_hat = 2 + U(rng), eps_hat = 1 + U(rng), twisting = 15 * sig(s, 0.5) + 5 * U(rng);
    const double f_hat = 10 * U(rng), omega_hat = 20 * U(rng), gamma_hat = 0.2 * U(rng), tau_s = 5 * U(rng);
    const double ddq_d = U(rng);
    const double c = solve_chi_dot_command(chi_dot_demand(chi, sw_s, p_hat, eps_hat, twisting, mu, a1), nu, a2);
    const double u = control_law_eq25(B, tau_s, gamma, gamma_hat, ddq_d, lambda, de, c, f_hat, omega_hat);
    const double bracket = observer_bracket_eq17(B, u + gamma_hat, p_hat, sw_s, tau_s, gamma, f_hat, ddq_d, lambda, de,
                                                 mu, chi, a1, nu, c, a2);
    // vartheta_dot = -sigma (bracket + Omega_hat) = sigma (eps_hat sw(s) + k1 sig^1/2(s) + xi).
    ASSERT_NEAR(bracket + omega_hat, -(eps_hat * sw_s + twisting), 1e-9);
  }
}

// ---- Super-twisting (Eq. 27) ----

TEST(CtlSuperTwisting, XiStepEq27) {
  SuperTwisting st(15.0, 10.0);
  st.reset();
  EXPECT_DOUBLE_EQ(st.term(0.04), 15.0 * 0.2);
  st.advance(1e-3, sgn(-0.04));
  EXPECT_DOUBLE_EQ(st.xi(), -0.01);
  EXPECT_DOUBLE_EQ(super_twisting_control_eq27(287.0, 2.87), -0.01);
}

TEST(CtlSuperTwisting, DrivesPerturbedIntegratorToZeroInFiniteTime) {
  // s_dot = -(k1 sig^1/2(s) + xi) + delta(t), |delta_dot| <= L = 6 < k2 = 10, k1 = 15 >
  // sqrt(4 L (k2 + L)/(k2 - L)) = 9.8 (Moreno & Osorio 2012 style sufficient conditions).
  SuperTwisting st(15.0, 10.0);
  st.reset();
  const double dt = 1e-5;
  double s = 2.0, reached = -1.0, worst_after = 0.0;
  for (long k = 0; k < 600000; ++k) {  // 6 s
    const double t = k * dt;
    const double delta = 1.0 + 2.0 * std::sin(3.0 * t);
    const double s_dot = -st.term(s) + delta;
    st.advance(dt, sgn(s));
    s += dt * s_dot;
    if (reached < 0.0 && std::abs(s) < 1e-5) reached = t;
    if (t >= 2.0) worst_after = std::max(worst_after, std::abs(s));
  }
  ASSERT_GT(reached, 0.0);
  EXPECT_LT(reached, 2.0);                                 // reached in finite time ...
  EXPECT_LT(worst_after, 1e-5);                            // ... and stays (|s| = O(dt^2) chattering only)
  EXPECT_NEAR(st.xi(), 1.0 + 2.0 * std::sin(18.0), 1e-2);  // xi has absorbed the perturbation
}
