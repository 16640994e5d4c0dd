// The switching gains of the JTF sliding-mode baselines (pid_smc, nftsmc) against what their
// switching term must reject (mrm/simulation/switching_bound.hpp, docs/controllers.md "The
// switching gain's bound"): the bound is computed from the model and the scenario, the defaults
// exceed it with a 20 % margin on every shipped arm, and a gain below it fails to track.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/switching_bound.hpp"

namespace {

mrm::Scenario shipped(const std::string& name) {
  return mrm::load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/" + name);
}

// The paper's disturbance on each shipped arm (mrm3, panda, ur5).
const char* const kShippedArms[] = {"paper_no_fault.yaml", "panda_fault.yaml", "ur5_fault.yaml"};

constexpr double kMargin = 1.2;  // the defaults' stated margin over the bound

mrm::RunSummary run(mrm::Scenario sc, const std::string& type, const std::string& gain, double k, double duration) {
  sc.simulation.duration = duration;
  mrm::ControllerSpec spec;
  spec.type = type;
  spec.where = {"test", 0, "controller.type"};
  if (!gain.empty()) spec.gains.push_back({gain, {k}, {"test", 0, "controller.gains." + gain}});
  return mrm::make_simulator(sc, spec)->run();
}

}  // namespace

// The disturbance part against the closed form: B max|d| of the paper's three expressions,
// max |0.3 sin t| = 0.3, max |0.3 sin t - 0.2 cos^2 t| = 0.3125 (sin t = -3/4), max |0.3 sin^2 t
// - 0.2 cos t| = 1/3 (cos t = -1/3), with B = 1/(3.45e-5 x 101); friction: viscous x max|dq_d| +
// Coulomb + Stribeck; and side: joint divides by gamma.
TEST(SwitchingBound, AgreesWithTheClosedFormOnThePaperScenario) {
  const mrm::Scenario sc = shipped("paper_no_fault.yaml");
  const auto b = mrm::switching_bounds(sc);
  ASSERT_EQ(b.size(), 3u);
  const double B = 1.0 / (3.45e-5 * 101.0);
  const double d[3] = {0.3, 0.3125, 1.0 / 3.0};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[static_cast<std::size_t>(i)].disturbance, B * d[i], 1e-3 * B * d[i]) << i;
  // Joint 1's reference speed peaks at 0.9 + 0.25 = 1.15 rad/s (t = 0).
  EXPECT_NEAR(b[0].friction, B * (2.0e-4 * 1.15 + 4.0e-3 + 2.0e-3), 1e-9 * B);
  EXPECT_EQ(b[0].coupling, 0.0);  // nothing precedes joint 1
  EXPECT_GT(b[2].coupling, 0.0);  // joint 3's rotor turns with joint 2
  EXPECT_LT(b[2].coupling, 0.1);
  const auto joint_side = mrm::switching_bounds(shipped("paper_no_fault_joint_side.yaml"));
  EXPECT_NEAR(joint_side[2].disturbance, b[2].disturbance / 101.0, 1e-12 * b[2].disturbance);
}

TEST(SwitchingBound, TheDefaultsMeetTheReachingConditionOnEveryShippedArm) {
  const double k_pid = mrm::PidSmcGains{}.k_switch;
  const double k_nft = mrm::NftsmcGains{}.k;
  for (const char* file : kShippedArms) {
    const mrm::Scenario sc = shipped(file);
    const auto bounds = mrm::switching_bounds(sc);
    ASSERT_EQ(static_cast<int>(bounds.size()), sc.model.dof());
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      EXPECT_GT(bounds[i].total(), 80.0) << file << " joint " << i + 1;  // the paper's 0.3 N m is ~86 rad/s^2
      EXPECT_GE(k_pid, kMargin * bounds[i].total()) << file << " joint " << i + 1;
      EXPECT_GE(k_nft, kMargin * bounds[i].total()) << file << " joint " << i + 1;
    }
  }
  // The paper's literal reading (k = 20 rad/s^2) does not.
  EXPECT_LT(mrm::NftsmcGains::paper().k, mrm::switching_bounds(shipped("paper_no_fault.yaml"))[0].total());
}

// Below the bound the switching term cannot hold the surface: with k at half the bound both
// baselines lose the reference by orders of magnitude; with the default they track.
TEST(SwitchingBound, AGainBelowTheBoundFailsToTrack) {
  const mrm::Scenario sc = shipped("paper_no_fault.yaml");
  double bound = 0.0;
  for (const auto& b : mrm::switching_bounds(sc)) bound = std::max(bound, b.total());
  for (const auto& [type, gain] : {std::pair<std::string, std::string>{"pid_smc", "k_switch"}, {"nftsmc", "k"}}) {
    const mrm::RunSummary good = run(sc, type, "", 0.0, 3.0);
    const mrm::RunSummary weak = run(sc, type, gain, 0.5 * bound, 3.0);
    ASSERT_FALSE(good.diverged) << type;
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_LT(good.joints[j].rmse, 1e-3) << type << " joint " << j + 1;
      EXPECT_GT(weak.joints[j].rmse, 100.0 * good.joints[j].rmse) << type << " joint " << j + 1;
    }
  }
}

// switching_gain_unit: motor_torque reads k as motor-side N m: k = 0.4 N m acts as 0.4 B rad/s^2.
TEST(SwitchingBound, AMotorSideGainIsConvertedThroughTheNominalMotor) {
  mrm::Scenario sc = shipped("paper_no_fault.yaml");
  sc.simulation.duration = 0.5;
  const double B = 1.0 / (3.45e-5 * 101.0);
  for (const auto& [type, gain] : {std::pair<std::string, std::string>{"pid_smc", "k_switch"}, {"nftsmc", "k"}}) {
    mrm::ControllerSpec torque;
    torque.type = type;
    torque.where = {"test", 0, "controller.type"};
    torque.gains.push_back({gain, {0.4}, {"test", 0, "controller.gains." + gain}});
    torque.options.push_back(
        {"switching_gain_unit", "motor_torque", {"test", 0, "controller.options.switching_gain_unit"}});
    mrm::ControllerSpec accel = torque;
    accel.gains[0].values = {0.4 * B};
    accel.options.clear();
    const mrm::RunSummary a = mrm::make_simulator(sc, torque)->run();
    const mrm::RunSummary b = mrm::make_simulator(sc, accel)->run();
    for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(a.joints[j].rmse, b.joints[j].rmse) << type;
  }
}
