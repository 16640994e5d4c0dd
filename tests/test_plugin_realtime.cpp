// Real-time contract for plugins: the host's path to a plugin's update() (DecentralizedController,
// the plugin's JointController, the C call) allocates, locks, prints and throws nothing, and the
// simulate loop with a plugin does none of these per step. The red case: the test plugin with
// `allocate: 1` (its update() mallocs once per call) is seen, once per joint and period.
#include <gtest/gtest.h>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"
#include "realtime_counter.hpp"

namespace rt = mrm::test_support::rt;
using namespace mrm;

namespace {

std::string plugin(const std::string& name) {
  const std::string cli = MRM_CLI;
  return cli.substr(0, cli.rfind('/')) + "/plugins/lib" + name + ".so";
}

Scenario scenario(double duration, const std::string& gains) {
  const std::string text = "robot: " + MRM_FIXTURES_DIR +
                           "/robots/mrm3_viscous.yaml\n"
                           "simulation: { duration: " +
                           std::to_string(duration) +
                           ", control_period: 1.0e-4, integrator: rk4, substeps: 1 }\n"
                           "reference:\n  q: [\"0.6*sin(1.5*t)\", \"0.5*(cos(2*t) - 1)\", \"0.3*sin(2*t)\"]\n"
                           "controller: { type: plugin, library: " +
                           plugin("mrm_test_plugin") + ", gains: " + gains + " }\n";
  return load_scenario_text(text, "scenario.yaml", ".");
}

// 10 000 updates of the 3-joint plugin controller, construction and reset excluded.
rt::Counts counts_of_updates(const std::string& gains) {
  const Scenario s = scenario(0.1, gains);
  const auto controller = make_scenario_controller(s);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3), dq = q, tau = q, qr = q, dqr = q, ddqr = q, u = q;
  controller->reset(ArmSignals{0.0, q, dq, tau, qr, dqr, ddqr});
  int bad = 0;
  rt::start();
  for (int k = 1; k <= 10000; ++k) {
    q[0] = 1e-5 * k;
    bad += controller->update(ArmSignals{1e-4 * k, q, dq, tau, qr, dqr, ddqr}, 1e-4, u) != ControlStatus::ok;
  }
  const rt::Counts counts = rt::stop();
  EXPECT_EQ(bad, 0);
  return counts;
}

rt::Counts counts_of_run(double duration) {
  const Scenario s = scenario(duration, "{ kp: 400, kd: 40 }");
  const auto sim = make_simulator(s);
  rt::start();
  const RunSummary r = sim->run(nullptr);
  const rt::Counts counts = rt::stop();
  EXPECT_FALSE(r.diverged);
  return counts;
}

}  // namespace

TEST(PluginRealTime, UpdatePathDoesNothingItMustNot) {
  const rt::Counts counts = counts_of_updates("{ kp: 400, kd: 40 }");
  EXPECT_TRUE(counts.none()) << counts;
}

TEST(PluginRealTime, RedCaseAPluginThatAllocatesInUpdateIsSeen) {
  const rt::Counts counts = counts_of_updates("{ kp: 400, kd: 40, allocate: 1 }");
  EXPECT_EQ(counts.allocations, 3 * 10000) << counts;
}

TEST(PluginRealTime, SimulateLoopWithAPluginDoesNothingPerStep) {
  const rt::Counts short_run = counts_of_run(0.05);
  const rt::Counts long_run = counts_of_run(1.0);
  EXPECT_EQ(short_run.allocations, long_run.allocations) << short_run << " vs " << long_run;
  EXPECT_EQ(short_run.locks, long_run.locks);
  EXPECT_EQ(short_run.writes, long_run.writes);
  EXPECT_EQ(short_run.throws, long_run.throws);
}
