// Every controller tracks the paper's reference (Eq. 33, joint 1) on a single joint with joint
// torque feedback, gravity, viscous friction, saturation at +-0.5 N m and an acceleration
// disturbance d(t) = 5 sin(t) + 2 rad/s^2, simulated independently of the project's plant
// (test_ctl_support.hpp). The arm starts on the reference. Bounds are about twice what the
// laws reach, so a regression in any of them fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "mrm/simulation/controller_factory.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;
using namespace mrm::ctl_test;

namespace {

double disturbance(double t) { return 5.0 * std::sin(t) + 2.0; }  // rad/s^2

TrackingResult track(const ControllerSpec& spec, const std::function<double(double)>& d = disturbance,
                     double duration = 10.0, double q0 = 0.0, double dq0 = 0.9 + 0.25) {
  const SingleJoint plant;
  const Model model = plant.model();
  auto c = make_controller(spec, ControllerContext{model, 1e-4, true});
  TrackingResult r = run_single_joint(*c, plant, d, duration, 1e-4, 2.0, q0, dq0);
  std::printf("%-40s max|e| %.3e  rms %.3e  max|u| %.3e  TV(u) %.3e\n", spec.type.c_str(), r.max_error_after_settle,
              r.rms_error_after_settle, r.max_abs_u, r.u_total_variation);
  return r;
}

// `type` with `preset: paper` (the paper's literal values). The baselines are pinned on this
// file's plant with the paper's k = 20 rad/s^2; the defaults' k = 117 rad/s^2 is checked against
// its bound in test_switching_bound.cpp.
ControllerSpec paper_spec(const std::string& type) {
  ControllerSpec s = spec_of(type);
  s.preset = "paper";
  return s;
}

// nn_itsmc with `preset: paper` (NnItsmcGains::paper()) and `changes`.
ControllerSpec paper_nn_itsmc(const std::map<std::string, double>& changes = {}) {
  ControllerSpec s = paper_spec("nn_itsmc");
  for (const auto& [name, value] : changes) add_gain(s, name, {value});
  return s;
}

void expect_healthy(const TrackingResult& r) {
  ASSERT_TRUE(r.finite);
  EXPECT_TRUE(r.status_ok);
  EXPECT_LT(r.max_abs_u, 0.5);  // never needs the saturation on this task
}

}  // namespace

TEST(CtlTracking, NnItsmc) {
  const TrackingResult r = track(spec_of("nn_itsmc"));
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 1e-4);  // measured 4.8e-6 rad
  EXPECT_LT(r.rms_error_after_settle, 5e-5);
}

TEST(CtlTracking, NnItsmcManifoldResolutionBeatsTheFullOne) {
  // Decision (a): putting the switching and super-twisting terms through the nu sig^a2 inverse
  // (`full`) breaks the sliding surface's invariance to the estimation residual; measured on this
  // joint: manifold 4.8e-6 rad, full 2.5e-2 rad.
  ControllerSpec full = spec_of("nn_itsmc");
  add_option(full, "loop_resolution", "full");
  EXPECT_GT(track(full).max_error_after_settle, 100.0 * track(spec_of("nn_itsmc")).max_error_after_settle);
}

TEST(CtlTracking, NnItsmcWithoutDisturbance) {
  const TrackingResult r = track(spec_of("nn_itsmc"), [](double) { return 0.0; });
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 3e-4);
}

TEST(CtlTracking, NnItsmcFromAnOffset) {
  const TrackingResult r = track(spec_of("nn_itsmc"), disturbance, 10.0, 0.1, 0.0);
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 0.08);
  EXPECT_LT(std::abs(r.e.back()), 0.05);
}

TEST(CtlTracking, NnItsmcEveryAblationStaysStable) {
  for (const char* part : {"observer", "f_network", "p_network", "compensator", "super_twisting", "eps_adaptation"}) {
    ControllerSpec s = spec_of("nn_itsmc");
    add_option(s, part, "false");
    SCOPED_TRACE(part);
    const TrackingResult r = track(s);
    expect_healthy(r);
    EXPECT_LT(r.max_error_after_settle, 0.4);
  }
  // The observer helps: without it the error is at least twice as large (on this single joint the
  // growing switching gain p_hat carries much of the load too; docs/reproduction.md has the
  // ablation on the paper's arm).
  ControllerSpec s = spec_of("nn_itsmc");
  add_option(s, "observer", "false");
  EXPECT_GT(track(s).max_error_after_settle, 2.0 * track(spec_of("nn_itsmc")).max_error_after_settle);
}

TEST(CtlTracking, NnItsmcDecisionE_BoundaryLayerRemovesChattering) {
  // The paper's laws: p_hat drifts up, so sgn chatters ever harder (measured TV 1e2 x the
  // boundary layer's).
  ControllerSpec sat = paper_nn_itsmc();
  add_option(sat, "switching", "saturation");
  const TrackingResult smooth = track(sat);
  const TrackingResult sign = track(paper_nn_itsmc());
  expect_healthy(smooth);
  EXPECT_LT(smooth.max_error_after_settle, 0.05);
  EXPECT_LT(smooth.u_total_variation, 0.01 * sign.u_total_variation);
  // The defaults' leakage already keeps p_hat down; the boundary layer still divides the total
  // variation by about 20 (measured 2.3 vs 44 N m).
  ControllerSpec sat_default = spec_of("nn_itsmc");
  add_option(sat_default, "switching", "saturation");
  const TrackingResult smooth_default = track(sat_default);
  expect_healthy(smooth_default);
  EXPECT_LT(smooth_default.u_total_variation, 0.1 * track(spec_of("nn_itsmc")).u_total_variation);
}

TEST(CtlTracking, NnItsmcDecisionD_DriftAndItsRemedies) {
  const int eps = 7, p = 5;
  // The literal Eq. 32 (the paper's values: no leakage, no bound) only grows eps_hat.
  const TrackingResult literal = track(paper_nn_itsmc());
  for (std::size_t i = 1; i < literal.diag.size(); ++i) ASSERT_GE(literal.diag[i][eps], literal.diag[i - 1][eps]);
  EXPECT_GT(literal.diag.back()[eps], 0.0);
  // Projection bounds hold.
  const ControllerSpec bounded = paper_nn_itsmc({{"eps_max", 1e-5}, {"w_p_max", 1e-4}});
  const TrackingResult b = track(bounded);
  expect_healthy(b);
  for (const auto& d : b.diag) {
    ASSERT_LE(d[eps], 1e-5);
    ASSERT_LE(d[p], 5 * 1e-4);  // p_hat = W_p^T Phi with |W_p,j| <= w_p_max, Phi_j <= 1
  }
  // Leakage keeps eps_hat below the literal law's value.
  const ControllerSpec leaky = paper_nn_itsmc({{"leakage", 5.0}});
  const TrackingResult l = track(leaky);
  expect_healthy(l);
  EXPECT_LT(l.diag.back()[eps], 0.5 * literal.diag.back()[eps]);
}

TEST(CtlTracking, PidSmc) {
  const TrackingResult r = track(paper_spec("pid_smc"));
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 1e-4);
  ControllerSpec sat = paper_spec("pid_smc");
  add_option(sat, "switching", "saturation");
  const TrackingResult smooth = track(sat);
  expect_healthy(smooth);
  EXPECT_LT(smooth.max_error_after_settle, 2e-4);
  EXPECT_LT(smooth.u_total_variation, 0.01 * r.u_total_variation);
}

TEST(CtlTracking, Nftsmc) {
  const TrackingResult r = track(paper_spec("nftsmc"));
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 2e-6);
  ControllerSpec sat = paper_spec("nftsmc");
  add_option(sat, "switching", "saturation");
  const TrackingResult smooth = track(sat);
  expect_healthy(smooth);
  EXPECT_LT(smooth.max_error_after_settle, 1e-3);
}

TEST(CtlTracking, PdJtfHasTheExpectedSteadyStateError) {
  const TrackingResult r = track(spec_of("pd_jtf"));
  expect_healthy(r);
  // A PD on the decoupled double integrator leaves e ~ d/kp: |d| <= 7 rad/s^2, kp = 900.
  EXPECT_LT(r.max_error_after_settle, 1.3 * 7.0 / 900.0);
  EXPECT_GT(r.max_error_after_settle, 0.5 * 7.0 / 900.0);
  // Without a disturbance the torque sensor removes the link's load: the error is tiny.
  const TrackingResult clean = track(spec_of("pd_jtf"), [](double) { return 0.0; });
  EXPECT_LT(clean.max_error_after_settle, 1e-4);
}

TEST(CtlTracking, ComputedTorqueWithExactModel) {
  // Exact model, no disturbance: only the discretization remains.
  const TrackingResult clean = track(spec_of("computed_torque"), [](double) { return 0.0; });
  expect_healthy(clean);
  EXPECT_LT(clean.max_error_after_settle, 1e-5);
  // The disturbance is not in the model: e ~ d/kp, as for PD-JTF.
  const TrackingResult r = track(spec_of("computed_torque"));
  expect_healthy(r);
  EXPECT_LT(r.max_error_after_settle, 1.3 * 7.0 / 900.0);
}
