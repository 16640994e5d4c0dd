// The baseline laws (pid_smc, nftsmc, pd_jtf) against their formulas, their nonsingularity,
// and computed_torque against the project's plant (it must invert it exactly).
#include <gtest/gtest.h>

#include <cmath>

#include "mrm/controllers/jtf_model.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/plant/plant.hpp"
#include "mrm/simulation/computed_torque.hpp"
#include "test_ctl_support.hpp"

using namespace mrm;

namespace {
JointSignals make_signals(double q, double dq, double tau_s, double q_ref, double dq_ref, double ddq_ref) {
  JointSignals in;
  in.q = q;
  in.dq = dq;
  in.tau_s = tau_s;
  in.q_ref = q_ref;
  in.dq_ref = dq_ref;
  in.ddq_ref = ddq_ref;
  return in;
}
}  // namespace

TEST(CtlJtf, CommandFormula) {
  const double B = jtf_input_gain(3.45e-5, 101.0);
  EXPECT_NEAR(B, 1.0 / (3.45e-5 * 101.0), 1e-12);
  EXPECT_NEAR(jtf_command(B, 2.0, 101.0, 10.0), 2.0 / 101.0 + 10.0 * 3.45e-5 * 101.0, 1e-15);
}

TEST(CtlPdJtf, LawFormula) {
  PdJtfGains g;
  PdJtfJointController c(g);
  const JointSignals in = make_signals(0.1, -0.2, 3.0, 0.05, 0.1, 0.7);
  c.reset(in);
  double u = 0.0;
  ASSERT_EQ(c.update(in, 1e-4, u), ControlStatus::ok);
  const double a = 0.7 - 60.0 * (-0.3) - 900.0 * 0.05;
  EXPECT_NEAR(u, 3.0 / 101.0 + a * 3.45e-5 * 101.0, 1e-15);
}

TEST(CtlPidSmc, LawFormulaAndIntegral) {
  PidSmcGains g = PidSmcGains::paper();  // kp 230, ki 98, kd 10, k_switch 20
  PidSmcJointController c(g, Switching::sign);
  const JointSignals in = make_signals(0.1, -0.2, 3.0, 0.05, 0.1, 0.7);
  c.reset(in);
  double u = 0.0;
  const double dt = 1e-3, e = 0.05, de = -0.3, Binv = 3.45e-5 * 101.0;
  ASSERT_EQ(c.update(in, dt, u), ControlStatus::ok);
  // First update: int(e) = 0, s = kp e + kd de = 11.5 - 3 > 0.
  EXPECT_NEAR(c.diagnostic(0), 230 * e + 10 * de, 1e-12);
  EXPECT_NEAR(u, 3.0 / 101.0 + Binv * (0.7 - (230 * de + 98 * e) / 10 - 20.0), 1e-14);
  ASSERT_EQ(c.update(in, dt, u), ControlStatus::ok);
  EXPECT_NEAR(c.diagnostic(1), dt * e * 2, 1e-15);                       // int(e) after two steps
  EXPECT_NEAR(c.diagnostic(0), 230 * e + 98 * dt * e + 10 * de, 1e-12);  // s used int(e) at t_k
}

TEST(CtlPidSmc, SlidingVariableDecreasesAtTheSwitchingRate) {
  // On the nominal double integrator q_dd = a, s_dot = -kd k_switch sgn(s).
  PidSmcGains g;
  PidSmcJointController c(g, Switching::sign);
  const double dt = 1e-5;
  double q = 0.01, dq = 0.0, u = 0.0;
  JointSignals in = make_signals(q, dq, 0.0, 0.0, 0.0, 0.0);
  c.reset(in);
  ASSERT_EQ(c.update(in, dt, u), ControlStatus::ok);
  const double s0 = c.diagnostic(0);
  for (int k = 1; k <= 100; ++k) {
    const double a = u * jtf_input_gain(g.rotor_inertia, g.gear_ratio);
    q += dt * dq + 0.5 * dt * dt * a;
    dq += dt * a;
    in = make_signals(q, dq, 0.0, 0.0, 0.0, 0.0);
    ASSERT_EQ(c.update(in, dt, u), ControlStatus::ok);
  }
  EXPECT_NEAR(c.diagnostic(0), s0 - 100 * dt * g.kd * g.k_switch, 1e-3 * std::abs(s0));
}

TEST(CtlNftsmc, NonsingularAtZeroVelocityError) {
  NftsmcGains g = NftsmcGains::paper();  // beta 35, p 5, q 3, lambda 7/5, k 20
  for (double e : {0.0, 1e-300, -0.3, 0.2}) {
    for (double de : {0.0, -0.0, 1e-300, -1e-12, 0.5}) {
      const double s = nftsmc_surface(g, e, de);
      const double a = nftsmc_error_acceleration(g, e, de, sgn(s));
      EXPECT_TRUE(std::isfinite(s)) << e << " " << de;
      EXPECT_TRUE(std::isfinite(a)) << e << " " << de;
    }
  }
  // At de = 0 the equivalent part vanishes and only the switching term is left.
  EXPECT_DOUBLE_EQ(nftsmc_error_acceleration(g, 0.1, 0.0, 1.0), -20.0);
  // lambda = 1 (|e|^0 at e = 0) is allowed and finite too.
  g.lambda = 1.0;
  EXPECT_TRUE(std::isfinite(nftsmc_error_acceleration(g, 0.0, 0.0, 0.0)));
  // Through the controller, from rest on the reference.
  NftsmcJointController c(NftsmcGains{}, Switching::sign);
  const JointSignals in = make_signals(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  c.reset(in);
  double u = 1.0;
  EXPECT_EQ(c.update(in, 1e-4, u), ControlStatus::ok);
  EXPECT_EQ(u, 0.0);
}

TEST(CtlNftsmc, SurfaceFormulaAndReachingIdentity) {
  NftsmcGains g = NftsmcGains::paper();  // k = 20 in the formula below
  const double e = -0.04, de = 0.3;
  EXPECT_NEAR(nftsmc_surface(g, e, de), e - std::pow(0.04, 1.4) + std::pow(0.3, 5.0 / 3.0) / 35.0, 1e-15);
  // With e_dd = the law's acceleration (no model error), s_dot = -(p/(q beta)) |de|^(p/q - 1) k sw(s):
  // check by a central difference along the flow.
  for (double sw : {-1.0, 0.0, 0.4}) {
    const double edd = nftsmc_error_acceleration(g, e, de, sw);
    const double h = 1e-6;
    const double sp = nftsmc_surface(g, e + h * de + 0.5 * h * h * edd, de + h * edd);
    const double sm = nftsmc_surface(g, e - h * de + 0.5 * h * h * edd, de - h * edd);
    const double s_dot = (sp - sm) / (2 * h);
    const double expected = -(5.0 / (3.0 * 35.0)) * std::pow(std::abs(de), 5.0 / 3.0 - 1.0) * 20.0 * sw;
    EXPECT_NEAR(s_dot, expected, 1e-6) << "sw = " << sw;
  }
}

TEST(CtlBaselines, NonFiniteAndInvalidPeriod) {
  PidSmcJointController pid(PidSmcGains{}, Switching::sign);
  NftsmcJointController nft(NftsmcGains{}, Switching::saturation);
  PdJtfJointController pd(PdJtfGains{});
  JointController* all[] = {&pid, &nft, &pd};
  for (JointController* c : all) {
    JointSignals in = make_signals(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
    c->reset(in);
    double u = 0.7;
    EXPECT_EQ(c->update(in, 0.0, u), ControlStatus::invalid_period);
    EXPECT_EQ(u, 0.7);
    in.dq = std::nan("");
    EXPECT_EQ(c->update(in, 1e-4, u), ControlStatus::non_finite);
    EXPECT_EQ(u, 0.0);
  }
}

TEST(CtlBaselines, GainValidation) {
  EXPECT_FALSE(PidSmcGains{}.validate());
  EXPECT_FALSE(NftsmcGains{}.validate());
  EXPECT_FALSE(PdJtfGains{}.validate());
  EXPECT_FALSE(ComputedTorqueGains{}.validate());
  PidSmcGains pid;
  pid.kd = 0.0;
  EXPECT_EQ(pid.validate().gain, "kd");
  NftsmcGains n;
  n.p = 7.0;  // p/q = 7/3 > 2
  EXPECT_EQ(n.validate().gain, "p");
  n = NftsmcGains{};
  n.lambda = 0.5;  // |e|^(lambda - 1) singular at e = 0
  EXPECT_EQ(n.validate().gain, "lambda");
  PdJtfGains pd;
  pd.rotor_inertia = 0.0;
  EXPECT_EQ(pd.validate().gain, "rotor_inertia");
  EXPECT_THROW(PidSmcJointController(pid, Switching::sign), std::invalid_argument);
}

// ---- computed_torque inverts the project's plant ----

class CtlComputedTorque : public ::testing::TestWithParam<bool> {};

TEST_P(CtlComputedTorque, ProducesTheCommandedAccelerationOnThePlant) {
  PlantModel pm;
  pm.model = ctl_test::three_joint_arm(GetParam());
  for (auto& m : pm.model.modules) {  // no saturation in this test
    m.rated_torque_min = -1e3;
    m.rated_torque_max = 1e3;
    m.friction.coulomb = 0.01;
    m.friction.smoothing_velocity = 0.05;
  }
  PlantData pd(pm);
  ComputedTorqueGains g;
  g.kp = 400.0;
  g.kd = 40.0;
  ComputedTorqueController ct(pm.model, std::vector<ComputedTorqueGains>(3, g));
  EXPECT_FALSE(ct.decentralized());
  Eigen::VectorXd q(3), dq(3), tau_s = Eigen::VectorXd::Zero(3), qr(3), dqr(3), ddqr(3), u(3);
  q << 0.3, -0.7, 1.1;
  dq << 1.5, -2.0, 0.8;
  qr << 0.25, -0.6, 1.0;
  dqr << 1.0, -1.5, 1.2;
  ddqr << 2.0, 0.5, -3.0;
  ArmSignals in{0.0, q, dq, tau_s, qr, dqr, ddqr};
  ct.reset(in);
  ASSERT_EQ(ct.update(in, 1e-4, u), ControlStatus::ok);
  ASSERT_EQ(plant_forward(pm, pd, 0.0, q, dq, u), PlantStatus::ok);
  const Eigen::VectorXd a = ddqr - 40.0 * (dq - dqr) - 400.0 * (q - qr);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pd.ddq[i], a[i], 1e-9 * (1.0 + std::abs(a[i]))) << "joint " << i;
}

INSTANTIATE_TEST_SUITE_P(RotorCoupling, CtlComputedTorque, ::testing::Values(false, true));
