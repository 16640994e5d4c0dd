// The assembled nn_itsmc joint controller: its update order, decisions (a)-(c) as they appear
// in the states, the ablation switches, and the status contract.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mrm/controllers/nn_itsmc.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;

namespace {

enum Diag { kS, kChi, kChiDotCmd, kOmegaHat, kFHat, kPHat, kGammaHat, kEpsHat, kXi, kIntegral };

JointSignals signals_at(double t, double q, double dq, double tau_s, double u_prev) {
  ctl_test::PaperReference ref;
  JointSignals in;
  in.t = t;
  in.q = q;
  in.dq = dq;
  in.tau_s = tau_s;
  in.q_ref = ref.q(t);
  in.dq_ref = ref.dq(t);
  in.ddq_ref = ref.ddq(t);
  in.u_prev = u_prev;
  return in;
}

// Runs the controller on the single-joint plant (Euler, fine enough for these checks) and
// calls check(controller, in, u, dt) after every update.
template <class Check>
void run(NnItsmcJointController& c, int steps, Check check) {
  const ctl_test::SingleJoint plant;
  const double dt = 1e-4;
  double q = 0.02, dq = 1.0, u = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt, d = 5.0 * std::sin(3 * t) + 1.0;
    const JointSignals in = signals_at(t, q, dq, plant.sensor_torque(q, dq, u, d), u);
    if (k == 0) c.reset(in);
    ASSERT_EQ(c.update(in, dt, u), ControlStatus::ok);
    check(c, in, u, dt);
    const double a = plant.acceleration(q, dq, u, d);
    q += dt * dq + 0.5 * dt * dt * a;
    dq += dt * a;
  }
}

}  // namespace

TEST(CtlNnItsmc, DiagnosticsAreNamed) {
  NnItsmcJointController c(NnItsmcGains{}, NnItsmcOptions{});
  const char* expected[] = {"s",     "chi",       "chi_dot_cmd", "omega_hat", "f_hat",
                            "p_hat", "gamma_hat", "eps_hat",     "xi",        "integral"};
  ASSERT_EQ(c.diagnostic_count(), 10);
  for (int k = 0; k < 10; ++k) EXPECT_STREQ(c.diagnostic_name(k), expected[k]);
  EXPECT_STREQ(c.diagnostic_name(10), "");
  EXPECT_STREQ(c.diagnostic_name(-1), "");
}

TEST(CtlNnItsmc, CommandIsTheClosedFormOfItsOwnEstimates) {
  // Decision (a), default `manifold`: c solves c + nu sig^a2(c) = -mu sig^a1(chi), and
  //   u = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat
  //                                      - (p_hat + eps_hat) sgn(s) - (k1 sig^1/2(s) + xi)),
  // which is Eq. (26) + (27) term by term with chi_dot := c.
  NnItsmcGains g;
  NnItsmcJointController c(g, NnItsmcOptions{});
  double eps_before = 0.0, xi_before = 0.0;
  run(c, 3000, [&](const NnItsmcJointController& cc, const JointSignals& in, double u, double) {
    const double B = cc.B(), de = in.dq - in.dq_ref;
    const double expected = in.tau_s / g.gear_ratio - cc.diagnostic(kGammaHat) +
                            (in.ddq_ref - g.lambda * de + cc.diagnostic(kChiDotCmd) - cc.diagnostic(kFHat) -
                             cc.diagnostic(kOmegaHat) - (cc.diagnostic(kPHat) + eps_before) * sgn(cc.diagnostic(kS)) -
                             (g.k1 * sig(cc.diagnostic(kS), 0.5) + xi_before)) /
                                B;
    ASSERT_NEAR(u, expected, 1e-12 * (1.0 + std::abs(u)));
    const double s = cc.diagnostic(kS), chi = cc.diagnostic(kChi), cdot = cc.diagnostic(kChiDotCmd);
    (void)s;
    const double w = -g.mu * sig(chi, g.alpha1);
    ASSERT_NEAR(cdot + g.nu * sig(cdot, g.alpha2), w, 1e-12 * (1.0 + std::abs(w)));
    eps_before = cc.diagnostic(kEpsHat);  // the states after this update are the next update's inputs
    xi_before = cc.diagnostic(kXi);
  });
}

TEST(CtlNnItsmc, FullLoopResolutionCommandIsTheClosedFormOfItsOwnEstimates) {
  // Decision (a)/(b): u = tau_s/gamma - Gamma_hat + B^-1 (ddq_d - lambda de + c - F_hat - Omega_hat),
  // and c solves c + nu sig^a2(c) = -mu sig^a1(chi) - (p_hat + eps_hat) sgn(s) - (k1 sig^1/2(s) + xi).
  NnItsmcGains g;
  NnItsmcOptions options;
  options.loop_resolution = LoopResolution::full;
  NnItsmcJointController c(g, options);
  double eps_before = 0.0, xi_before = 0.0;
  run(c, 3000, [&](const NnItsmcJointController& cc, const JointSignals& in, double u, double) {
    const double B = cc.B(), de = in.dq - in.dq_ref;
    const double expected =
        in.tau_s / g.gear_ratio - cc.diagnostic(kGammaHat) +
        (in.ddq_ref - g.lambda * de + cc.diagnostic(kChiDotCmd) - cc.diagnostic(kFHat) - cc.diagnostic(kOmegaHat)) / B;
    ASSERT_NEAR(u, expected, 1e-12 * (1.0 + std::abs(u)));
    const double s = cc.diagnostic(kS), chi = cc.diagnostic(kChi), cdot = cc.diagnostic(kChiDotCmd);
    const double w =
        -g.mu * sig(chi, g.alpha1) - (cc.diagnostic(kPHat) + eps_before) * sgn(s) - (g.k1 * sig(s, 0.5) + xi_before);
    ASSERT_NEAR(cdot + g.nu * sig(cdot, g.alpha2), w, 1e-12 * (1.0 + std::abs(w)));
    eps_before = cc.diagnostic(kEpsHat);  // the states after this update are the next update's inputs
    xi_before = cc.diagnostic(kXi);
  });
}

TEST(CtlNnItsmc, DecisionA_SurfaceIntegralUsesTheCommandedChiDot) {
  NnItsmcGains g;
  NnItsmcJointController c(g, NnItsmcOptions{});
  double integral_before = 0.0;
  run(c, 2000, [&](const NnItsmcJointController& cc, const JointSignals&, double, double dt) {
    const double increment = cc.diagnostic(kIntegral) - integral_before;
    const double expected =
        dt * (g.mu * sig(cc.diagnostic(kChi), g.alpha1) + g.nu * sig(cc.diagnostic(kChiDotCmd), g.alpha2));
    ASSERT_NEAR(increment, expected, 1e-15 + 1e-12 * std::abs(expected));
    ASSERT_NEAR(cc.diagnostic(kS), cc.diagnostic(kChi) + integral_before, 1e-14);
    integral_before = cc.diagnostic(kIntegral);
  });
}

TEST(CtlNnItsmc, DecisionC_ObserverIsFedTheOwnCommandPlusGammaHat) {
  // vartheta = Omega_hat - sigma s. With B tau := B (u + Gamma_hat) the observer's increment is
  // exactly dt sigma (eps_hat sgn(s) + k1 sig^1/2(s) + xi) (the nu sig^a2 and mu terms cancel);
  // had it used u alone, it would differ by dt sigma B Gamma_hat. The paper's gains: without
  // leakage and projection eps_hat's step can be undone exactly below.
  const NnItsmcGains g = NnItsmcGains::paper();
  NnItsmcJointController c(g, NnItsmcOptions{});
  bool first = true;
  double vartheta_next_expected = 0.0, max_gamma = 0.0;
  run(c, 5000, [&](const NnItsmcJointController& cc, const JointSignals&, double, double dt) {
    const double s = cc.diagnostic(kS);
    const double vartheta = cc.diagnostic(kOmegaHat) - g.sigma * s;
    if (!first) {
      ASSERT_NEAR(vartheta, vartheta_next_expected, 1e-9 * (1.0 + std::abs(vartheta)));
    }
    first = false;
    // eps_hat and xi after this update were advanced from their values at t_k: undo that step.
    const double eps_k = cc.diagnostic(kEpsHat) - dt * g.psi * std::abs(s);
    const double xi_k = cc.diagnostic(kXi) - dt * g.k2 * sgn(s);
    vartheta_next_expected = vartheta + dt * g.sigma * (eps_k * sgn(s) + g.k1 * sig(s, 0.5) + xi_k);
    max_gamma = std::max(max_gamma, std::abs(cc.diagnostic(kGammaHat)));
  });
  EXPECT_GT(max_gamma, 0.0);  // the compensator was active, so the test distinguishes u from u + Gamma_hat
}

TEST(CtlNnItsmc, AblationSwitchesZeroTheTermAndFreezeTheState) {
  struct Case {
    const char* name;
    bool NnItsmcOptions::*flag;
    int diag;
  } cases[] = {{"observer", &NnItsmcOptions::observer, kOmegaHat},
               {"f_network", &NnItsmcOptions::f_network, kFHat},
               {"p_network", &NnItsmcOptions::p_network, kPHat},
               {"compensator", &NnItsmcOptions::compensator, kGammaHat},
               {"super_twisting", &NnItsmcOptions::super_twisting, kXi},
               {"eps_adaptation", &NnItsmcOptions::eps_adaptation, kEpsHat}};
  for (const Case& cs : cases) {
    SCOPED_TRACE(cs.name);
    // On: the term moves away from 0.
    {
      NnItsmcJointController c(NnItsmcGains{}, NnItsmcOptions{});
      double largest = 0.0;
      run(c, 3000, [&](const NnItsmcJointController& cc, const JointSignals&, double, double) {
        largest = std::max(largest, std::abs(cc.diagnostic(cs.diag)));
      });
      EXPECT_GT(largest, 0.0);
    }
    // Off: exactly 0 all along.
    NnItsmcOptions o;
    o.*(cs.flag) = false;
    NnItsmcJointController c(NnItsmcGains{}, o);
    run(c, 3000, [&](const NnItsmcJointController& cc, const JointSignals&, double, double) {
      ASSERT_EQ(cc.diagnostic(cs.diag), 0.0);
    });
  }
}

TEST(CtlNnItsmc, StatusContract) {
  NnItsmcJointController c(NnItsmcGains{}, NnItsmcOptions{});
  JointSignals in = signals_at(0.0, 0.1, 0.0, 0.0, 0.0);
  c.reset(in);
  double u = 0.123;
  EXPECT_EQ(c.update(in, 0.0, u), ControlStatus::invalid_period);
  EXPECT_EQ(c.update(in, -1e-4, u), ControlStatus::invalid_period);
  EXPECT_EQ(c.update(in, std::nan(""), u), ControlStatus::invalid_period);
  EXPECT_EQ(c.update(in, INFINITY, u), ControlStatus::invalid_period);
  EXPECT_EQ(u, 0.123);  // untouched
  // An invalid period leaves the states alone: the next valid update equals a fresh one.
  NnItsmcJointController fresh(NnItsmcGains{}, NnItsmcOptions{});
  fresh.reset(in);
  double u1 = 0.0, u2 = 0.0;
  EXPECT_EQ(c.update(in, 1e-4, u1), ControlStatus::ok);
  EXPECT_EQ(fresh.update(in, 1e-4, u2), ControlStatus::ok);
  EXPECT_EQ(u1, u2);
  // Non-finite signals: u = 0 and non_finite.
  JointSignals bad = in;
  bad.q = std::nan("");
  u = 0.5;
  EXPECT_EQ(c.update(bad, 1e-4, u), ControlStatus::non_finite);
  EXPECT_EQ(u, 0.0);
  bad = in;
  bad.tau_s = INFINITY;
  u = 0.5;
  EXPECT_EQ(c.update(bad, 1e-4, u), ControlStatus::non_finite);
  EXPECT_EQ(u, 0.0);
}

TEST(CtlNnItsmc, ResetRestartsFromScratch) {
  NnItsmcJointController c(NnItsmcGains{}, NnItsmcOptions{});
  std::vector<double> first, second;
  run(c, 1000, [&](const NnItsmcJointController&, const JointSignals&, double u, double) { first.push_back(u); });
  run(c, 1000, [&](const NnItsmcJointController&, const JointSignals&, double u, double) { second.push_back(u); });
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]);
}

TEST(CtlNnItsmc, RejectsInvalidGainsInCode) {
  NnItsmcGains g;
  g.alpha2 = 2.0;
  EXPECT_THROW(NnItsmcJointController(g, NnItsmcOptions{}), std::invalid_argument);
  EXPECT_FALSE(NnItsmcGains{}.validate());
}
