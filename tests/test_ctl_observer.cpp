// The disturbance observer of the proposed controller (Eq. 16-19) inside the full nn_itsmc
// joint controller, on a simulated double integrator q_dd = B (u - tau_s/gamma) + d(t) with
// tau_s = 0. The networks and eps_hat are switched off so that Omega contains only d, and
// with ideal weights Eq. (19) says Omega_tilde_dot = Omega_dot - sigma Omega_tilde: Omega_hat is
// d through the first-order lag sigma/(s + sigma).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "mrm/controllers/nn_itsmc.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;

namespace {

struct ObserverRun {
  std::vector<double> t, d, omega_hat, e;
};

ObserverRun run_double_integrator(const std::function<double(double)>& d, double duration, bool super_twisting = true) {
  NnItsmcGains g;  // paper gains: sigma = 15
  NnItsmcOptions o;
  o.f_network = o.p_network = o.compensator = o.eps_adaptation = false;
  o.super_twisting = super_twisting;
  NnItsmcJointController c(g, o);
  const double B = c.B(), dt = 1e-4;
  ctl_test::PaperReference ref;
  double q = ref.q(0.0), dq = ref.dq(0.0), u = 0.0;  // start on the reference
  ObserverRun r;
  const long steps = static_cast<long>(duration / dt);
  for (long k = 0; k <= steps; ++k) {
    const double t = k * dt;
    JointSignals in;
    in.t = t;
    in.q = q;
    in.dq = dq;
    in.tau_s = 0.0;
    in.q_ref = ref.q(t);
    in.dq_ref = ref.dq(t);
    in.ddq_ref = ref.ddq(t);
    in.u_prev = u;
    if (k == 0) c.reset(in);
    EXPECT_EQ(c.update(in, dt, u), ControlStatus::ok);
    if (k % 10 == 0) {
      r.t.push_back(t);
      r.d.push_back(d(t));
      r.omega_hat.push_back(c.diagnostic(3));
      r.e.push_back(q - in.q_ref);
    }
    // Exact ZOH integration of q_dd = B u + d(t) with d evaluated mid-step (d varies slowly).
    const double a = B * u + d(t + 0.5 * dt);
    q += dt * dq + 0.5 * dt * dt * a;
    dq += dt * a;
  }
  return r;
}

}  // namespace

TEST(CtlObserver, DiagnosticIndexIsOmegaHat) {
  NnItsmcJointController c(NnItsmcGains{}, NnItsmcOptions{});
  EXPECT_STREQ(c.diagnostic_name(3), "omega_hat");
}

TEST(CtlObserver, ConvergesOnConstantDisturbance) {
  const double d0 = 40.0;  // rad/s^2 (about 0.14 N m on the motor side)
  const ObserverRun r = run_double_integrator([&](double) { return d0; }, 3.0);
  // Omega_hat(0) = 0; time constant 1/sigma = 67 ms: after 1.5 s (22 time constants) the
  // estimate equals d to within discretization error.
  double worst = 0.0, peak_e = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] >= 1.5) worst = std::max(worst, std::abs(r.omega_hat[i] - d0));
    peak_e = std::max(peak_e, std::abs(r.e[i]));
  }
  EXPECT_LT(worst, 1e-3 * d0);
  // The tracking error the unobserved step leaves behind stays bounded and then decays
  // monotonically (slowly: on s = 0, chi_dot + nu sig^a2(chi_dot) = -mu chi^3, docs/controllers.md).
  EXPECT_LT(peak_e, 0.2);
  // From 1 s on (after the overshoot of the observer's transient, measured -1.1e-2 rad at 0.8 s),
  // compared 50 ms apart: the sign switching superimposes a ripple of ~1e-5 rad.
  const std::size_t lag = static_cast<std::size_t>(0.05 / (r.t[1] - r.t[0]));
  for (std::size_t i = lag; i < r.t.size(); ++i) {
    if (r.t[i - lag] >= 1.0) {
      ASSERT_LT(std::abs(r.e[i]), std::abs(r.e[i - lag]) + 1e-9) << "t = " << r.t[i];
    }
  }
  // And it rises like 1 - exp(-sigma t): at t = 1/sigma it is at 63 % (+- a few % for the
  // closed-loop transient of s).
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    if (std::abs(r.t[i] - 1.0 / 15.0) < 5e-4) {
      EXPECT_NEAR(r.omega_hat[i] / d0, 1.0 - std::exp(-1.0), 0.05);
    }
  }
}

TEST(CtlObserver, TracksSlowSinusoidWithFirstOrderLag) {
  const double A = 40.0, w = 0.5, sigma = 15.0;
  const ObserverRun r = run_double_integrator([&](double t) { return A * std::sin(w * t); }, 16.0);
  // Steady-state error of sigma/(s + sigma): amplitude A w / sqrt(w^2 + sigma^2) = 1.333.
  const double predicted = A * w / std::sqrt(w * w + sigma * sigma);
  double worst = 0.0;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= 3.0) worst = std::max(worst, std::abs(r.omega_hat[i] - r.d[i]));
  EXPECT_NEAR(worst, predicted, 0.05 * predicted);
  EXPECT_LT(worst, 0.04 * A);  // i.e. it tracks: 3 % of the amplitude
}

TEST(CtlObserver, WorksWithoutTheSuperTwistingTerm) {
  const double d0 = -25.0;
  const ObserverRun r = run_double_integrator([&](double) { return d0; }, 2.0, false);
  EXPECT_NEAR(r.omega_hat.back(), d0, 1e-3 * std::abs(d0));
}
