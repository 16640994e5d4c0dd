// Each fault type does what it says; the applied torque never leaves the true limits.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "mrm/plant/plant.hpp"
#include "test_support.hpp"

using namespace mrm;

namespace {

FaultSpec fault(FaultKind kind, int joint, double at) { return {joint, at, std::move(kind), {"test", 0, "faults"}}; }

struct Fixture {
  explicit Fixture(std::vector<FaultSpec> faults, DisturbanceSpec dist = {})
      : pm{test_support::mrm3(), std::move(dist), std::move(faults)}, pd(pm) {}
  PlantModel pm;
  PlantData pd;
  Eigen::VectorXd q = Eigen::Vector3d(0.2, -0.4, 0.6), dq = Eigen::Vector3d(0.5, -1.0, 0.3);
};

}  // namespace

TEST(Faults, FailureRemovesAllTorqueFromItsStartOn) {
  Fixture f({fault(ActuatorFailure{}, 1, 2.0)});
  const Eigen::VectorXd u = Eigen::Vector3d(0.1, 0.2, -0.3);
  plant_actuate(f.pm, f.pd, 1.999, f.q, f.dq, u);
  EXPECT_DOUBLE_EQ(f.pd.tau[1], 0.2);
  plant_actuate(f.pm, f.pd, 2.0, f.q, f.dq, u);
  EXPECT_EQ(f.pd.tau[1], 0.0);
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.1);
  EXPECT_DOUBLE_EQ(f.pd.tau[2], -0.3);
}

TEST(Faults, LossOfEffectivenessScalesTheSaturatedTorque) {
  FaultSpec loe = fault(LossOfEffectiveness{.fraction = 0.35}, 2, 0.0);
  Fixture f({loe});
  plant_actuate(f.pm, f.pd, 0.0, f.q, f.dq, Eigen::Vector3d(0.1, 0.2, -0.3));
  EXPECT_DOUBLE_EQ(f.pd.tau[2], 0.65 * -0.3);
  plant_actuate(f.pm, f.pd, 0.0, f.q, f.dq, Eigen::Vector3d(0.1, 0.2, 0.9));  // beyond the rated 0.5
  EXPECT_DOUBLE_EQ(f.pd.tau[2], 0.65 * 0.5);
}

TEST(Faults, TorqueLimitsFaultCapsAsymmetrically) {
  FaultSpec lim = fault(TorqueLimitsFault{.limit_min = -0.2, .limit_max = 0.3}, 0, 1.0);
  Fixture f({lim});
  plant_actuate(f.pm, f.pd, 0.5, f.q, f.dq, Eigen::Vector3d(0.45, 0, 0));
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.45);  // rated limits before the fault
  plant_actuate(f.pm, f.pd, 1.0, f.q, f.dq, Eigen::Vector3d(0.45, 0, 0));
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.3);
  plant_actuate(f.pm, f.pd, 1.0, f.q, f.dq, Eigen::Vector3d(-0.45, 0, 0));
  EXPECT_DOUBLE_EQ(f.pd.tau[0], -0.2);
  EXPECT_DOUBLE_EQ(f.pd.limit_max[0], 0.3);
}

TEST(Faults, BiasAndAdditiveTorqueAddInsideTheLimits) {
  FaultSpec bias = fault(BiasFault{.torque = 0.05}, 0, 0.0);
  FaultSpec add = fault(AdditiveFault{.domain = FaultDomain::torque, .expr = "0.1*sin(theta) + 0.5*tau"}, 1, 0.0);
  Fixture f({bias, add});
  plant_actuate(f.pm, f.pd, 0.0, f.q, f.dq, Eigen::Vector3d(0.1, 0.2, 0.0));
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.15);
  EXPECT_NEAR(f.pd.tau[1], 0.2 + 0.1 * std::sin(-0.4) + 0.5 * 0.2, 1e-15);
  plant_actuate(f.pm, f.pd, 0.0, f.q, f.dq, Eigen::Vector3d(0.49, 0.2, 0.0));
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.5);  // the actuator cannot exceed its true limit
}

TEST(Faults, AccelerationDomainFaultEntersAsInEquation2) {
  // Eq. (2) adds phi to the joint's acceleration equation; in the coupled system the change of
  // q'' is A^{-1} (I_m gamma^2 phi e_i).
  FaultSpec add = fault(AdditiveFault{.domain = FaultDomain::acceleration, .expr = "1.5*sin(theta)"}, 0, 0.0);
  Fixture with({add});
  Fixture without({});
  const Eigen::VectorXd u = Eigen::Vector3d(0.1, 0.05, -0.02);
  ASSERT_EQ(plant_forward(with.pm, with.pd, 0.0, with.q, with.dq, u), PlantStatus::ok);
  ASSERT_EQ(plant_forward(without.pm, without.pd, 0.0, without.q, without.dq, u), PlantStatus::ok);
  const JointModule& m = with.pm.model.modules[0];
  const double phi = 1.5 * std::sin(0.2);
  EXPECT_DOUBLE_EQ(with.pd.phi[0], phi);
  Eigen::MatrixXd A(3, 3);
  plant_system_matrix(with.pm, with.pd, with.q, A);
  const Eigen::VectorXd expected =
      A.partialPivLu().solve(Eigen::Vector3d(m.rotor_inertia * m.gear_ratio * m.gear_ratio * phi, 0, 0));
  EXPECT_LT((with.pd.ddq - without.pd.ddq - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_DOUBLE_EQ(with.pd.tau[0], without.pd.tau[0]);  // not an actuator torque
}

TEST(Faults, FaultActsFromTheFirstIntegratorStageAtOrAfterItsStart) {
  // RK4 stages sit at t, t+h/2, t+h/2, t+h. A failure at t+h/2 changes this step; one just after
  // t+h does not.
  const double h = 1e-3;
  auto step_with_failure_at = [&](double at) {
    Fixture f({fault(ActuatorFailure{}, 0, at)});
    PlantState x{f.q, f.dq};
    EXPECT_EQ(plant_step(f.pm, f.pd, x, 0.0, h, Eigen::Vector3d(0.3, 0, 0), Integrator::rk4), PlantStatus::ok);
    return x.dq[0];
  };
  const double none = step_with_failure_at(1.0);
  EXPECT_NE(step_with_failure_at(0.5 * h), none);
  EXPECT_NE(step_with_failure_at(h), none);
  EXPECT_EQ(step_with_failure_at(h * (1 + 1e-9)), none);
}

TEST(Faults, JointSideDisturbanceIsDividedByTheGearRatio) {
  DisturbanceSpec motor{true, DisturbanceSide::motor, {"0.3*sin(t)", "0", "0"}, {"test", 0, "disturbance"}};
  DisturbanceSpec joint{true, DisturbanceSide::joint, {"0.3*sin(t)", "0", "0"}, {"test", 0, "disturbance"}};
  Fixture a({}, motor), b({}, joint);
  plant_actuate(a.pm, a.pd, 1.0, a.q, a.dq, Eigen::Vector3d::Zero());
  plant_actuate(b.pm, b.pd, 1.0, b.q, b.dq, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(a.pd.d[0], 0.3 * std::sin(1.0));
  EXPECT_DOUBLE_EQ(b.pd.d[0], 0.3 * std::sin(1.0) / 101.0);
}

TEST(Faults, AppliedTorqueNeverExceedsTheTrueLimits) {
  FaultSpec lim = fault(TorqueLimitsFault{.limit_min = -0.3, .limit_max = 0.1}, 1, 0.3);
  FaultSpec bias = fault(BiasFault{.torque = 0.4}, 1, 0.1);
  FaultSpec add = fault(AdditiveFault{.domain = FaultDomain::torque, .expr = "3*sin(40*t)"}, 0, 0.2);
  FaultSpec loe = fault(LossOfEffectiveness{.fraction = 0.5}, 2, 0.0);
  Fixture f({lim, bias, add, loe});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), t(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double time = t(rng);
    plant_actuate(f.pm, f.pd, time, f.q, f.dq, Eigen::Vector3d(u(rng), u(rng), u(rng)));
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(f.pd.tau[i], f.pd.limit_max[i]);
      ASSERT_GE(f.pd.tau[i], f.pd.limit_min[i]);
    }
  }
}

TEST(Faults, ReuseOfTheActuationSeesAChangeOfTheStateAnExpressionReads) {
  // plant_actuate reuses its outputs when t, u and, for expressions that read them, q and dq
  // are unchanged: a new q must reach an expression of theta2 (another joint's angle) ...
  FaultSpec add = fault(AdditiveFault{.domain = FaultDomain::torque, .expr = "0.1*theta2"}, 0, 0.0);
  Fixture f({add});
  const Eigen::VectorXd u = Eigen::Vector3d(0.1, 0.0, 0.0);
  plant_actuate(f.pm, f.pd, 0.5, f.q, f.dq, u);
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.1 + 0.1 * -0.4);
  Eigen::VectorXd q2 = f.q;
  q2[1] = 0.3;
  plant_actuate(f.pm, f.pd, 0.5, q2, f.dq, u);
  EXPECT_DOUBLE_EQ(f.pd.tau[0], 0.1 + 0.1 * 0.3);
  // ... and of dtheta, as well as a new time to an expression of t.
  DisturbanceSpec dist{true, DisturbanceSide::motor, {"t + dtheta", "0", "0"}, {"test", 0, "disturbance"}};
  Fixture g({}, dist);
  plant_actuate(g.pm, g.pd, 0.5, g.q, g.dq, u);
  EXPECT_DOUBLE_EQ(g.pd.d[0], 0.5 + 0.5);
  Eigen::VectorXd dq2 = g.dq;
  dq2[0] = 2.0;
  plant_actuate(g.pm, g.pd, 0.5, g.q, dq2, u);
  EXPECT_DOUBLE_EQ(g.pd.d[0], 0.5 + 2.0);
  plant_actuate(g.pm, g.pd, 0.75, g.q, dq2, u);
  EXPECT_DOUBLE_EQ(g.pd.d[0], 0.75 + 2.0);
}

// Incipient faults (docs/file_formats.md, faults: ramp): the applied torque, by hand.
TEST(IncipientFaults, LossOfEffectivenessAndBiasRampInLinearly) {
  Fixture f({fault(LossOfEffectiveness{.fraction = 0.5, .ramp = 0.2}, 1, 1.0),
             fault(BiasFault{.torque = 0.02, .ramp = 0.1}, 2, 1.0)});
  const Eigen::VectorXd u = Eigen::Vector3d(0.1, 0.1, 0.1);  // within every joint's rated limits
  auto applied = [&](double t) {
    plant_actuate(f.pm, f.pd, t, f.q, f.dq, u);
    return Eigen::Vector3d(f.pd.tau);
  };
  // Before the onset: nothing.
  EXPECT_EQ(applied(0.9), Eigen::Vector3d(0.1, 0.1, 0.1));
  // At the onset r = 0; half way through the loss's ramp (t = 1.1): 0.1 (1 - 0.5 * 0.5) = 0.075;
  // the bias at t = 1.05, half its ramp: 0.1 + 0.01.
  EXPECT_EQ(applied(1.0), Eigen::Vector3d(0.1, 0.1, 0.1));
  EXPECT_NEAR(applied(1.1)[1], 0.075, 1e-15);
  EXPECT_NEAR(applied(1.05)[2], 0.11, 1e-15);
  // Full size after the ramp: 0.05 and 0.12; joint 1 untouched.
  const Eigen::Vector3d late = applied(1.5);
  EXPECT_NEAR(late[1], 0.05, 1e-15);
  EXPECT_NEAR(late[2], 0.12, 1e-15);
  EXPECT_EQ(late[0], 0.1);
  // ramp 0 is the abrupt fault.
  EXPECT_EQ(ramp_in(1.0, 1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(ramp_in(1.05, 1.0, 0.1), 0.5);
  EXPECT_EQ(ramp_in(0.9, 1.0, 0.1), 0.0);
  EXPECT_EQ(ramp_in(1.2, 1.0, 0.1), 1.0);
}

// Intermittent (period, duty): on in [at + m period, at + (m + duty) period), by hand on
// dyadic times; a ramp still runs from the onset.
TEST(IntermittentFaults, LossOfEffectivenessSwitchesOnAndOff) {
  FaultSpec loe = fault(LossOfEffectiveness{.fraction = 0.5, .ramp = 1.0}, 0, 1.0);
  loe.period = 0.5;
  loe.duty = 0.25;  // on in [1, 1.125), [1.5, 1.625), [2, 2.125), ...
  Fixture f({loe});
  const Eigen::VectorXd u = Eigen::Vector3d(0.4, 0, 0);
  auto tau_at = [&](double t) {
    plant_actuate(f.pm, f.pd, t, f.q, f.dq, u);
    return f.pd.tau[0];
  };
  EXPECT_EQ(tau_at(0.75), 0.4);
  EXPECT_EQ(tau_at(1.0), 0.4);                          // on, r = 0
  EXPECT_EQ(tau_at(1.0625), 0.4 * (1 - 0.5 * 0.0625));  // on, r = 0.0625
  EXPECT_EQ(tau_at(1.125), 0.4);                        // off
  EXPECT_EQ(tau_at(1.25), 0.4);
  EXPECT_EQ(tau_at(1.5), 0.4 * (1 - 0.5 * 0.5));  // on again, r = 0.5
  EXPECT_EQ(tau_at(1.75), 0.4);
  EXPECT_EQ(tau_at(2.0), 0.4 * 0.5);  // on, full size
  EXPECT_EQ(tau_at(2.25), 0.4);
}

// A stuck fault locks only at a control instant (plant_actuate's control_instant): integrator
// stages before it pass the torque; after it every call gets the locked value; plant_reset_faults
// releases it.
TEST(StuckFaults, LockOnlyAtAControlInstant) {
  Fixture f({fault(StuckActuator{}, 1, 1.0)});
  auto tau_at = [&](double t, double u1, bool control) {
    plant_actuate(f.pm, f.pd, t, f.q, f.dq, Eigen::Vector3d(0, u1, 0), control);
    return f.pd.tau[1];
  };
  EXPECT_EQ(tau_at(0.5, 0.1, true), 0.1);    // before the onset
  EXPECT_EQ(tau_at(1.05, 0.2, false), 0.2);  // after it, but not a control instant: not locked
  EXPECT_EQ(tau_at(1.1, 0.3, true), 0.3);    // the first control instant >= at: locks at 0.3
  EXPECT_EQ(tau_at(1.15, -0.4, false), 0.3);
  EXPECT_EQ(tau_at(1.2, 0.45, true), 0.3);
  EXPECT_EQ(tau_at(1.2, 0.45, false), 0.3);
  plant_reset_faults(f.pd);
  EXPECT_EQ(tau_at(1.2, 0.45, false), 0.45);
  EXPECT_EQ(tau_at(1.3, 0.25, true), 0.25);
  EXPECT_EQ(tau_at(1.4, 0.0, true), 0.25);
}
