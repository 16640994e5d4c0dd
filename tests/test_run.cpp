// make_simulator: the one way to build a run. The scenario's controller keeps its gains; another
// controller type runs with its own defaults; a bad type or gain is an InputError.
#include <gtest/gtest.h>

#include <string>

#include "input_error_checks.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

namespace {

// 0.05 s of the paper's reference on mrm3 with pid_smc, its switching gain set in the file.
const std::string kScenario =
    "robot: mrm3\n"
    "simulation: {duration: 0.05}\n"
    "reference: {q: [\"0.6*sin(1.5*t)\", \"0.5*sin(0.4*t)\", \"0.6*sin(2*t)\"]}\n"
    "disturbance: {side: motor, torque: [\"0.3*sin(t)\", \"0\", \"0\"]}\n"
    "controller: {type: pid_smc, gains: {k_switch: 400}}\n";

mrm::Scenario scenario(const std::string& text = kScenario) {
  return mrm::load_scenario_text(text, "scenario.yaml", ".");
}

double rmse1(const mrm::RunSummary& s) { return s.joints[0].rmse; }

}  // namespace

TEST(MakeSimulator, RunsTheScenariosControllerWithItsGains) {
  const mrm::Scenario sc = scenario();
  const auto sim = mrm::make_simulator(sc);
  EXPECT_EQ(sim->scenario().controller.type, "pid_smc");
  ASSERT_EQ(sim->scenario().controller.gains.size(), 1u);
  const double with_gain = rmse1(sim->run());
  // Naming the scenario's own type changes nothing; the gain matters (default k_switch = 117).
  EXPECT_EQ(rmse1(mrm::make_simulator(sc, "pid_smc")->run()), with_gain);
  const double default_gain = rmse1(
      mrm::make_simulator(scenario(mrm::test_support::replace(kScenario, ", gains: {k_switch: 400}", "")))->run());
  EXPECT_NE(default_gain, with_gain);
}

TEST(MakeSimulator, AnotherTypeRunsWithItsDefaultGains) {
  const auto sim = mrm::make_simulator(scenario(), "nftsmc");
  EXPECT_EQ(sim->scenario().controller.type, "nftsmc");
  EXPECT_TRUE(sim->scenario().controller.gains.empty());  // k_switch is pid_smc's, not nftsmc's
  const mrm::RunSummary s = sim->run();
  EXPECT_FALSE(s.diverged);
  EXPECT_EQ(s.steps, 500);
}

TEST(MakeSimulator, BadInputIsAnInputError) {
  try {
    (void)mrm::make_simulator(scenario(), "no_such_controller");
    ADD_FAILURE() << "no InputError";
  } catch (const mrm::InputError& e) {
    EXPECT_EQ(e.key(), "--controller");
    EXPECT_NE(std::string(e.what()).find("no_such_controller"), std::string::npos) << e.what();
  }
  try {
    (void)mrm::make_simulator(scenario(mrm::test_support::replace(kScenario, "k_switch: 400", "k_switch: -1")));
    ADD_FAILURE() << "no InputError";
  } catch (const mrm::InputError& e) {
    mrm::test_support::expect_input_error(e, "scenario.yaml", 5, "controller.gains.k_switch", ">= 0");
  }
}

// make_simulator(scenario, spec): a study's or campaign's controller entry replaces the
// scenario's controller, with the entry's own gains and preset, and its errors at its own lines.
TEST(MakeSimulator, AControllerSpecReplacesTheScenariosController) {
  const mrm::Scenario with_gain = scenario();
  const mrm::Scenario nftsmc = scenario(mrm::test_support::replace(kScenario, "{type: pid_smc, gains: {k_switch: 400}}",
                                                                   "{type: nftsmc, preset: paper}"));
  // The scenario's own controller block, given as a spec to another scenario, runs the same.
  const auto sim = mrm::make_simulator(nftsmc, with_gain.controller);
  EXPECT_EQ(sim->scenario().controller.type, "pid_smc");
  EXPECT_EQ(sim->scenario().controller.preset, "default");
  EXPECT_EQ(rmse1(sim->run()), rmse1(mrm::make_simulator(with_gain)->run()));
  // The spec's gain matters (the default k_switch differs from 400).
  mrm::ControllerSpec plain = with_gain.controller;
  plain.gains.clear();
  EXPECT_NE(rmse1(mrm::make_simulator(nftsmc, plain)->run()), rmse1(mrm::make_simulator(with_gain)->run()));
  // A bad gain in the spec is reported at the spec's entry.
  mrm::ControllerSpec bad = with_gain.controller;
  bad.gains[0].values = {-1.0};
  bad.gains[0].where = {"study.yaml", 7, "controllers[1].gains.k_switch"};
  try {
    (void)mrm::make_simulator(nftsmc, bad);
    ADD_FAILURE() << "no InputError";
  } catch (const mrm::InputError& e) {
    mrm::test_support::expect_input_error(e, "study.yaml", 7, "controllers[1].gains.k_switch", ">= 0");
  }
}
