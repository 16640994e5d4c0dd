// Simulator step mode (reset + step with given motor-side torques): the commands a run issued,
// fed back step by step, reproduce the run's states bitwise (the same stages in the same order).
#include <gtest/gtest.h>

#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

using namespace mrm;

namespace {

struct Instant {
  double t;
  Eigen::VectorXd q, dq, u, tau_s, q_meas;
};

// Every control instant of a run (output.every = 1).
class Recorder final : public TrajectorySink {
 public:
  std::vector<Instant> rows;
  void begin(const Simulator&) override {}
  void row(const Simulator& s) override {
    rows.push_back({s.time(), s.state().q, s.state().dq, s.command(), s.sensor_torque(), s.measured_q()});
  }
  void end(const Simulator&) override {}
};

void expect_steps_reproduce_run(Scenario sc) {
  sc.output.every = 1;
  Recorder rec;
  const RunSummary summary = make_simulator(sc)->run(&rec);
  ASSERT_FALSE(summary.diverged);
  ASSERT_EQ(static_cast<long>(rec.rows.size()), summary.steps + 1);
  auto sim = make_simulator(sc);
  for (int pass = 0; pass < 2; ++pass) {  // the second pass after reset() repeats the first
    sim->reset();
    for (std::size_t k = 0; k < rec.rows.size(); ++k) {
      const Instant& r = rec.rows[k];
      ASSERT_EQ(sim->time(), r.t) << k;
      ASSERT_EQ(sim->step_index(), static_cast<long>(k));
      ASSERT_TRUE(sim->state().q == r.q) << "pass " << pass << " k " << k;
      ASSERT_TRUE(sim->state().dq == r.dq) << k;
      ASSERT_TRUE(sim->sensor_torque() == r.tau_s) << k;
      ASSERT_TRUE(sim->measured_q() == r.q_meas) << k;
      if (k + 1 < rec.rows.size()) {
        ASSERT_EQ(sim->step(r.u), PlantStatus::ok);
      }
    }
  }
}

}  // namespace

TEST(SimulatorStep, OpenLoopCommandsReproduceTheRun) {
  expect_steps_reproduce_run(load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml"));
}

TEST(SimulatorStep, ClosedLoopCommandsWithFaultsAndNoiseReproduceTheRun) {
  // The paper's fault scenario (the controller's commands recorded, then fed back), with sensor
  // noise so that reset() must restart the noise sequence too.
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/paper_fault.yaml");
  sc.simulation.duration = 0.2;
  sc.faults[0].at = 0.05;
  sc.sensors.q_noise_std = 1e-5;
  sc.sensors.seed = 3;
  expect_steps_reproduce_run(sc);
}

TEST(SimulatorStep, RunAgainRepeatsTheRunNoiseIncluded) {
  // run() starts from the scenario's initial state with the sensor noise restarted: a second
  // run(), or a run() after stepping, gives the first run's trajectory bitwise.
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/paper_fault.yaml");
  sc.simulation.duration = 0.1;
  sc.output.every = 1;
  sc.sensors.q_noise_std = 1e-5;
  sc.sensors.seed = 3;
  auto sim = make_simulator(sc);
  Recorder first, second, after_steps;
  sim->run(&first);
  sim->run(&second);
  sim->reset();
  for (int k = 0; k < 10; ++k) ASSERT_EQ(sim->step(first.rows[static_cast<std::size_t>(k)].u), PlantStatus::ok);
  sim->run(&after_steps);
  for (const Recorder* again : {&second, &after_steps}) {
    ASSERT_EQ(again->rows.size(), first.rows.size());
    for (std::size_t k = 0; k < first.rows.size(); ++k) {
      ASSERT_TRUE(again->rows[k].q == first.rows[k].q) << k;
      ASSERT_TRUE(again->rows[k].q_meas == first.rows[k].q_meas) << k;
      ASSERT_TRUE(again->rows[k].u == first.rows[k].u) << k;
    }
  }
}
