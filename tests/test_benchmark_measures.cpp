// The benchmark's measures (docs/benchmark.md, "Measures") against hand-computed cases: a
// recovery time on a constructed error signal, CVaR90 of small samples, the control effort of
// constant and ramp commands, and the simulator's peak error and recovery time after the onset
// equal to those computed from the true trajectory (not the noisy measurement).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/episode_metrics.hpp"
#include "mrm/simulation/run.hpp"

using namespace mrm;

TEST(Measures, RecoveryTimeOnAConstructedErrorSignal) {
  // t = 0, 0.1, ..., 1.0; onset 0.3; threshold 0.01 rad. The spike at 0.1 is before the onset
  // (ignored); |e| dips below at 0.6 and 0.7, is above again at 0.8 and stays below from 0.9:
  // t_r = 0.9, recovery time 0.6 s.
  std::vector<double> t, e{0.0, 0.5, 0.0, 0.05, -0.03, 0.02, 0.005, -0.004, 0.02, 0.003, -0.001};
  for (int k = 0; k <= 10; ++k) t.push_back(0.1 * k);
  EXPECT_DOUBLE_EQ(recovery_time(t, e, 0.3, 0.01), 0.9 - 0.3);
  // Above the threshold at the last instant: never.
  e.back() = 0.2;
  EXPECT_EQ(recovery_time(t, e, 0.3, 0.01), std::numeric_limits<double>::infinity());
  // Exactly at the threshold counts as recovered (|e| <= threshold).
  e.back() = 0.01;
  EXPECT_DOUBLE_EQ(recovery_time(t, e, 0.3, 0.01), 0.9 - 0.3);
  // Never above after the onset: the first instant at or after it.
  EXPECT_EQ(recovery_time(t, std::vector<double>(11, 0.001), 0.25, 0.01), t[3] - 0.25);
  // No instant at or after the onset: not applicable.
  EXPECT_TRUE(std::isnan(recovery_time(t, e, 2.0, 0.01)));
}

TEST(Measures, CvarIsTheMeanOfTheWorstTenthOfTheEpisodes) {
  std::vector<double> x;
  for (int k = 1; k <= 20; ++k) x.push_back(k);
  EXPECT_DOUBLE_EQ(cvar_sorted(x, 0.9), (19.0 + 20.0) / 2.0);  // ceil(0.1 * 20) = 2 values
  x.resize(10);
  EXPECT_DOUBLE_EQ(cvar_sorted(x, 0.9), 10.0);  // 1 value
  x.clear();
  for (int k = 1; k <= 25; ++k) x.push_back(k);
  EXPECT_DOUBLE_EQ(cvar_sorted(x, 0.9), 24.0);  // ceil(2.5) = 3: (23 + 24 + 25) / 3
  EXPECT_DOUBLE_EQ(cvar_sorted({4.0}, 0.9), 4.0);
  EXPECT_TRUE(std::isnan(cvar_sorted({}, 0.9)));
}

namespace {
Scenario scenario(const std::string& body) {
  return load_scenario_text("robot: " + MRM_FIXTURES_DIR + "/robots/mrm3_viscous.yaml\n" + body, "scenario.yaml", ".");
}
}  // namespace

TEST(Measures, ControlEffortOfHeldCommands) {
  // 1000 periods of 1e-4 s. Constant u: u^2 T. The ramp u = 0.01 t held over each period:
  // sum_{k<1000} (0.01 k dt)^2 dt = 1e-4 dt^3 (999 * 1000 * 1999 / 6).
  const Scenario s = scenario(
      "simulation: { duration: 0.1, control_period: 1.0e-4 }\n"
      "controller: { type: open_loop, torque: [\"0.05\", \"-0.02\", \"0.01*t\"] }\n");
  const RunSummary r = make_simulator(s)->run();
  ASSERT_FALSE(r.diverged);
  EXPECT_NEAR(r.joints[0].control_effort, 0.05 * 0.05 * 0.1, 1e-15);
  EXPECT_NEAR(r.joints[1].control_effort, 0.02 * 0.02 * 0.1, 1e-15);
  const double dt = 1e-4;
  EXPECT_NEAR(r.joints[2].control_effort, 1e-4 * dt * dt * dt * (999.0 * 1000.0 * 1999.0 / 6.0), 1e-20);
  // Without faults, the after-onset measures are not applicable.
  EXPECT_TRUE(std::isnan(r.joints[0].peak_error_after_fault));
  EXPECT_TRUE(std::isnan(r.joints[0].recovery_time));
}

namespace {
// The true error q - q_ref at every control instant.
struct ErrorRecorder : TrajectorySink {
  std::vector<double> t;
  std::vector<std::vector<double>> e;
  void begin(const Simulator& sim) override { e.assign(static_cast<std::size_t>(sim.dof()), {}); }
  void row(const Simulator& sim) override {
    t.push_back(sim.time());
    for (int i = 0; i < sim.dof(); ++i) e[i].push_back(sim.state().q[i] - sim.q_ref()[i]);
  }
  void end(const Simulator&) override {}
};
}  // namespace

TEST(Measures, PeakErrorAndRecoveryAfterOnsetAreThoseOfTheTrueError) {
  // pd_jtf with soft gains and a loss of effectiveness at 0.1 s on joint 2; noisy sensors (the
  // measures use the true q, not the measured one).
  const Scenario s = scenario(
      "simulation: { duration: 0.6, control_period: 1.0e-4 }\n"
      "reference:\n  q: [\"0.3*sin(2*t)\", \"0.2 + 0.3*sin(3*t)\", \"0.1*t\"]\n"
      "initial_state: { q: [0.02, 0.25, -0.03], dq: [0, 0, 0] }\n"
      "faults:\n  - { type: loss_of_effectiveness, joint: 2, at: 0.1, fraction: 0.6 }\n"
      "sensors: { noise: { q: 1.0e-3 }, seed: 4 }\n"
      "controller: { type: pd_jtf, gains: { kp: 100, kd: 20 } }\n"
      "output: { every: 1 }\n");
  ErrorRecorder rec;
  const RunSummary r = make_simulator(s)->run(&rec);
  ASSERT_FALSE(r.diverged);
  bool some_recovered = false;
  for (int i = 0; i < 3; ++i) {
    double peak = 0.0;
    for (std::size_t k = 0; k < rec.t.size(); ++k)
      if (rec.t[k] >= 0.1) peak = std::max(peak, std::abs(rec.e[i][k]));
    EXPECT_EQ(r.joints[i].peak_error_after_fault, peak) << i;
    const double rt = recovery_time(rec.t, rec.e[i], 0.1, kRecoveryThreshold);
    EXPECT_EQ(r.joints[i].recovery_time, rt) << i;
    some_recovered = some_recovered || (std::isfinite(rt) && rt > 0.01);
  }
  EXPECT_TRUE(some_recovered) << "the case should have a joint that takes time to recover";
}
