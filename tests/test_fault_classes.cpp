// The benchmark's fault classes (docs/benchmark.md, "Fault classes") in whole runs, against
// hand-computed cases: a stuck actuator's applied torque equals the one at the first control
// instant at or after the onset, exactly, and the plant integrates that torque; an intermittent
// fault's on and off instants; sensor faults change what the controller reads and nothing else
// (the true state and every metric are those of the same run without them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

using namespace mrm;

namespace {

Scenario scenario(const std::string& body) {
  return load_scenario_text("robot: " + MRM_FIXTURES_DIR + "/robots/mrm3_viscous.yaml\n" + body, "scenario.yaml", ".");
}

struct Instant {
  double t;
  Eigen::VectorXd q, dq, u, tau, tau_s, q_meas, dq_meas, tau_s_meas;
};

class Recorder final : public TrajectorySink {
 public:
  std::vector<Instant> rows;
  void begin(const Simulator&) override {}
  void row(const Simulator& s) override {
    rows.push_back({s.time(), s.state().q, s.state().dq, s.command(), s.applied_torque(), s.sensor_torque(),
                    s.measured_q(), s.measured_dq(), s.measured_tau_s()});
  }
  void end(const Simulator&) override {}
};

const std::string kOpenLoop =
    "simulation: { duration: 0.5, control_period: 0.01 }\n"
    "initial_state: { q: [0.1, -0.2, 0.3], dq: [0, 0, 0] }\n"
    "output: { every: 1 }\n";

}  // namespace

TEST(StuckActuator, AppliedTorqueIsTheOneAtTheFirstControlInstantAtOrAfterOnset) {
  // Onset 0.125 s between the control instants 0.12 and 0.13: the torque is locked at t = 0.13
  // (k = 13) at u(0.13) = 0.05 + 0.1 sin(0.91) (within the rated 0.5 N m: saturation leaves it).
  const Scenario s = scenario(kOpenLoop +
                              "controller: { type: open_loop, torque: [\"0.05 + 0.1*sin(7*t)\", \"0.02*t\", "
                              "\"0.3*cos(5*t)\"] }\n"
                              "faults:\n  - { type: stuck, joint: 1, at: 0.125 }\n");
  Recorder rec;
  ASSERT_FALSE(make_simulator(s)->run(&rec).diverged);
  ASSERT_EQ(rec.rows.size(), 51U);
  const double locked = rec.rows[13].u[0];
  EXPECT_NEAR(locked, 0.05 + 0.1 * std::sin(7 * 0.13), 1e-15);
  for (std::size_t k = 0; k < rec.rows.size(); ++k) {
    const Instant& r = rec.rows[k];
    EXPECT_EQ(r.tau[0], k < 13 ? r.u[0] : locked) << "k " << k;
    EXPECT_EQ(r.tau[1], r.u[1]) << "k " << k;  // the other joints are not touched
    EXPECT_EQ(r.tau[2], r.u[2]) << "k " << k;
  }
  EXPECT_NE(rec.rows[40].u[0], locked);  // the command moved on; the actuator did not
}

TEST(StuckActuator, ThePlantIntegratesTheLockedTorque) {
  // Stuck at 0 on joint 1 with u = 0.05 + 0.1 sin(7 t): locked at u(0) = 0.05 from the start, the
  // run is bitwise the open-loop run with the constant 0.05 (every RK4 stage sees the locked value).
  const std::string ctl = "controller: { type: open_loop, torque: [\"0.05 + 0.1*sin(7*t)\", \"0.02*t\", \"0\"] }\n";
  const Scenario stuck = scenario(kOpenLoop + ctl + "faults:\n  - { type: stuck, joint: 1, at: 0 }\n");
  const Scenario constant =
      scenario(kOpenLoop + "controller: { type: open_loop, torque: [\"0.05\", \"0.02*t\", \"0\"] }\n");
  const Scenario free = scenario(kOpenLoop + ctl);
  Recorder a, b, c;
  make_simulator(stuck)->run(&a);
  make_simulator(constant)->run(&b);
  make_simulator(free)->run(&c);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    ASSERT_TRUE(a.rows[k].q == b.rows[k].q) << k;
    ASSERT_TRUE(a.rows[k].dq == b.rows[k].dq) << k;
  }
  EXPECT_GT(std::abs(a.rows.back().q[0] - c.rows.back().q[0]), 1e-3);  // and the fault matters
}

TEST(StuckActuator, LocksAfterSaturationAndEarlierFaultsAndRelocksOnANewRun) {
  // u = 0.8 + t on joint 3 saturates at 0.5; a loss of 40 % listed before the stuck: locked at
  // 0.6 * 0.5 = 0.3 at t = 0.2, whatever the command does later; a second run() locks afresh.
  const Scenario s = scenario(kOpenLoop +
                              "controller: { type: open_loop, torque: [\"0\", \"0\", \"0.8 + t\"] }\n"
                              "faults:\n"
                              "  - { type: loss_of_effectiveness, joint: 3, at: 0.1, fraction: 0.4 }\n"
                              "  - { type: stuck, joint: 3, at: 0.2 }\n");
  auto sim = make_simulator(s);
  for (int pass = 0; pass < 2; ++pass) {
    Recorder rec;
    sim->run(&rec);
    EXPECT_EQ(rec.rows[5].tau[2], 0.5);
    EXPECT_EQ(rec.rows[15].tau[2], 0.6 * 0.5);
    for (std::size_t k = 20; k < rec.rows.size(); ++k) EXPECT_EQ(rec.rows[k].tau[2], 0.6 * 0.5) << k;
  }
}

TEST(IntermittentFault, FailureIsOnInTheFirstDutyOfEachPeriod) {
  // Failure on joint 2 from 0.1 s, period 0.1 s, duty 0.3: no torque in [0.1, 0.13), [0.2, 0.23),
  // ...: at the instants k = 10, 11, 12, 20, 21, 22, ..., 50; the command everywhere else. The
  // switching times are taken as reached within 1e-9 periods (30 * 0.01 - 0.1 computes to
  // 0.19999999999999998, and 0.43 - 0.1 to 0.32999999999999996 > 3.3 periods - 1e-9).
  const Scenario s = scenario(kOpenLoop +
                              "controller: { type: open_loop, torque: [\"0\", \"0.1\", \"0\"] }\n"
                              "faults:\n  - { type: failure, joint: 2, at: 0.1, period: 0.1, duty: 0.3 }\n");
  Recorder rec;
  make_simulator(s)->run(&rec);
  ASSERT_EQ(rec.rows.size(), 51U);
  const std::vector<int> off{10, 11, 12, 20, 21, 22, 30, 31, 32, 40, 41, 42, 50};
  for (int k = 0; k <= 50; ++k) {
    const bool failed = std::find(off.begin(), off.end(), k) != off.end();
    EXPECT_EQ(rec.rows[static_cast<std::size_t>(k)].tau[1], failed ? 0.0 : 0.1) << "k " << k;
  }
}

TEST(SensorFaultRun, TheControllerReadsTheFaultySignalsTheStateAndMetricsStayTrue) {
  // A closed loop (pd_jtf) would react to what it reads; open loop does not, so the true state
  // and every metric must equal those of the same run without the sensor faults (a zero bias at
  // the same onset keeps the "after onset" measures' onset), bitwise.
  const std::string base = kOpenLoop +
                           "reference: { q: [\"0.1 + 0.2*t\", \"-0.2\", \"0.3*cos(t)\"] }\n"
                           "controller: { type: open_loop, torque: [\"0.05*sin(3*t)\", \"0.08\", \"-0.03*t\"] }\n"
                           "sensors: { noise: { dq: 1.0e-3 }, seed: 9 }\n"
                           "faults:\n  - { type: bias, joint: 1, at: 0.1, torque: 0 }\n";
  const Scenario plain = scenario(base);
  const Scenario faulty = scenario(base +
                                   "  - { type: sensor_bias, joint: 1, at: 0.1, signal: tau_s, value: 0.25 }\n"
                                   "  - { type: sensor_drift, joint: 2, at: 0.2, signal: tau_s, rate: 0.5 }\n"
                                   "  - { type: sensor_gain, joint: 3, at: 0.1, signal: tau_s, gain: 0.5 }\n"
                                   "  - { type: sensor_noise, joint: 2, at: 0.1, signal: dq, std: 0.1 }\n"
                                   "  - { type: sensor_dropout, joint: 3, at: 0.3, signal: dq }\n"
                                   "  - { type: sensor_bias, joint: 2, at: 0.1, signal: q, value: 0.01 }\n"
                                   "  - { type: sensor_quantization, joint: 1, at: 0.1, signal: q, step: 0.05 }\n");
  Recorder a, b;
  const RunSummary ra = make_simulator(plain)->run(&a);
  const RunSummary rb = make_simulator(faulty)->run(&b);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k < a.rows.size(); ++k) {
    ASSERT_TRUE(a.rows[k].q == b.rows[k].q) << k;
    ASSERT_TRUE(a.rows[k].dq == b.rows[k].dq) << k;
    ASSERT_TRUE(a.rows[k].tau_s == b.rows[k].tau_s) << k;
    ASSERT_TRUE(a.rows[k].tau == b.rows[k].tau) << k;
    ASSERT_TRUE(a.rows[0].dq_meas == b.rows[0].dq_meas);  // before the onset: the same readings
  }
  EXPECT_EQ(ra.rmse_total, rb.rmse_total);
  for (int i = 0; i < 3; ++i) {
    const JointStats &x = ra.joints[static_cast<std::size_t>(i)], &y = rb.joints[static_cast<std::size_t>(i)];
    EXPECT_EQ(x.rmse, y.rmse);
    EXPECT_EQ(x.rmse_after_fault, y.rmse_after_fault);
    EXPECT_EQ(x.peak_error_after_fault, y.peak_error_after_fault);
    EXPECT_EQ(x.max_abs_error, y.max_abs_error);
    EXPECT_EQ(x.max_abs_tau, y.max_abs_tau);
    EXPECT_EQ(x.control_effort, y.control_effort);
  }
  // What the controller read, by hand, at t = 0.4 (k = 40).
  const Instant& r = b.rows[40];
  const Instant& t = a.rows[40];
  EXPECT_EQ(r.tau_s_meas[0], r.tau_s[0] + 0.25);
  EXPECT_EQ(r.tau_s_meas[1], r.tau_s[1] + 0.5 * (r.t - 0.2));
  EXPECT_EQ(r.tau_s_meas[2], r.tau_s[2] * 0.5);
  EXPECT_EQ(r.q_meas[1], r.q[1] + 0.01);
  EXPECT_EQ(r.q_meas[0], 0.05 * std::round(r.q[0] / 0.05));
  EXPECT_EQ(r.dq_meas[2], b.rows[30].dq_meas[2]);  // held since the first sample at 0.3
  EXPECT_NE(r.dq_meas[2], t.dq_meas[2]);
  EXPECT_GT(std::abs(r.dq_meas[1] - t.dq_meas[1]), 0.0);  // the extra noise
  EXPECT_EQ(r.dq_meas[0], t.dq_meas[0]);                  // the base noise is as without the faults
}

TEST(SensorFaultRun, AClosedLoopReactsToAFaultyTorqueSensor) {
  // The same with pd_jtf, which feeds tau_s back: a torque-sensor bias changes its commands and
  // so the true trajectory (the controller sees the faulty signal).
  const std::string base =
      "simulation: { duration: 0.3, control_period: 1.0e-3 }\n"
      "reference: { q: [\"0.1*sin(2*t)\", \"0\", \"0\"] }\n"
      "controller: { type: pd_jtf }\n"
      "faults:\n  - { type: bias, joint: 1, at: 0.1, torque: 0 }\n";
  const RunSummary a = make_simulator(scenario(base))->run();
  const RunSummary b =
      make_simulator(scenario(base + "  - { type: sensor_bias, joint: 1, at: 0.1, signal: tau_s, value: 2 }\n"))->run();
  EXPECT_NE(a.joints[0].rmse_after_fault, b.joints[0].rmse_after_fault);
}
