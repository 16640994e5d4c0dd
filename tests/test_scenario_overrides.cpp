// Key-path overrides (what a campaign draws): each edits the parsed file before the loader's
// checks, so an overridden scenario is checked exactly like a file; a bad path or value is
// reported at the override's `where` (the campaign's file and line), naming the path.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "input_error_checks.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

using mrm::InputError;
using mrm::ScenarioOverride;

namespace {

const std::string kBase = std::string(MRM_FIXTURES_DIR) + "/campaign_base.yaml";

// One override, reported (when bad) at campaign.yaml:LINE with its path as the key.
ScenarioOverride at_line(int line, const std::string& path, const std::string& yaml) {
  return ScenarioOverride{path, yaml, mrm::SourceLocation{"campaign.yaml", line, path}};
}

mrm::Scenario load(const std::vector<ScenarioOverride>& overrides) { return mrm::load_scenario_file(kBase, overrides); }

// Expects loading (and building the run) with `overrides` to fail at campaign.yaml:line.
void expect_bad(const std::vector<ScenarioOverride>& overrides, int line, const std::string& key,
                const std::string& word) {
  try {
    (void)mrm::make_simulator(load(overrides));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    mrm::test_support::expect_input_error(e, "campaign.yaml", line, key, word);
  }
}

}  // namespace

TEST(ScenarioOverrides, NoneLoadsTheFileAsItIs) {
  const mrm::Scenario s = load({});
  EXPECT_EQ(s.faults[0].at, 1.0);
  EXPECT_EQ(s.faults[0].where.file, kBase);
  EXPECT_EQ(s.faults[0].where.line, 15);
}

TEST(ScenarioOverrides, ReplaceValuesOfTheScenarioAndOfItsRobot) {
  const mrm::Scenario s =
      load({at_line(3, "faults[0].at", "0.35"), at_line(4, "faults[0].joint", "3"), at_line(5, "parameters.A", "0.125"),
            at_line(6, "controller.type", "pid_smc"), at_line(7, "robot.modules[2].link.mass", "0.9"),
            at_line(8, "reference.q", "[\"0\", \"sin(t)\", \"B\"]")});
  EXPECT_EQ(s.faults[0].at, 0.35);
  EXPECT_EQ(s.faults[0].joint, 2);
  EXPECT_EQ(std::get<mrm::LossOfEffectiveness>(s.faults[0].kind).fraction, 0.0);  // the rest of the fault is the file's
  EXPECT_EQ(s.parameters[0].value, 0.125);
  EXPECT_EQ(s.parameters[1].value, 0.2);
  EXPECT_EQ(s.controller.type, "pid_smc");
  EXPECT_EQ(s.controller.where.file, "campaign.yaml");  // later checks of an overridden value name the override
  EXPECT_EQ(s.controller.where.line, 6);
  EXPECT_EQ(s.model.modules[2].mass, 0.9);
  EXPECT_EQ(s.model.modules[1].mass, load({}).model.modules[1].mass);
  EXPECT_EQ(s.reference.q[1], "sin(t)");
  // Applied in order: the last one wins.
  EXPECT_EQ(load({at_line(1, "faults[0].at", "0.2"), at_line(2, "faults[0].at", "0.4")}).faults[0].at, 0.4);
}

TEST(ScenarioOverrides, AMissingKeyInAMapIsCreated) {
  // campaign_base.yaml has no sensors and no controller gains.
  const mrm::Scenario s = load({at_line(2, "sensors.noise.q", "1.0e-5"), at_line(3, "controller.gains.k_switch", "40"),
                                at_line(4, "parameters.C", "2")});
  EXPECT_EQ(s.sensors.q_noise_std, 1.0e-5);
  EXPECT_EQ(s.sensors.dq_noise_std, 0.0);
  ASSERT_EQ(s.controller.gains.size(), 1u);
  EXPECT_EQ(s.controller.gains[0].name, "k_switch");
  EXPECT_EQ(s.controller.gains[0].values, std::vector<double>{40});
  EXPECT_EQ(s.controller.gains[0].where.line, 3);
  EXPECT_EQ(s.parameters.size(), 3u);
  // Created like any key: the schema decides (here: nn_itsmc has no k_switch).
  expect_bad({at_line(3, "controller.gains.k_switch", "40")}, 3, "controller.gains.k_switch", "");
  EXPECT_NO_THROW((void)mrm::make_simulator(
      load({at_line(2, "controller.type", "pid_smc"), at_line(3, "controller.gains.k_switch", "40")})));
}

TEST(ScenarioOverrides, APathOutsideTheSchemaIsReportedAtTheOverride) {
  expect_bad({at_line(9, "sensors.nosie.q", "1e-5")}, 9, "sensors.nosie", "did you mean \"noise\"");
  expect_bad({at_line(9, "faults[0].att", "0.5")}, 9, "faults[0].att", "did you mean \"at\"");
  expect_bad({at_line(9, "simulations.duration", "1")}, 9, "simulations", "did you mean \"simulation\"");
  expect_bad({at_line(9, "robot.modules[0].link.masss", "1")}, 9, "robot.modules[0].link.masss",
             "did you mean \"mass\"");
}

TEST(ScenarioOverrides, ABadValueIsReportedAtTheOverride) {
  expect_bad({at_line(11, "faults[0].at", "soon")}, 11, "faults[0].at", "a finite number >= 0");
  expect_bad({at_line(11, "faults[0].at", "\"0.5\"")}, 11, "faults[0].at", "not a quoted string");
  expect_bad({at_line(11, "faults[0].joint", "[1]")}, 11, "faults[0].joint", "a joint number");
  expect_bad({at_line(11, "controller.type", "[nn_itsmc]")}, 11, "controller.type", "a controller type");
  expect_bad({at_line(11, "faults[0].at", "[1, 2")}, 11, "faults[0].at", "valid YAML");
  expect_bad({at_line(11, "reference.q", "[\"0\", \"sin(t\", \"0\"]")}, 11, "reference.q[1]", "a valid expression");
  expect_bad({at_line(11, "reference.q", "[\"0\", \"0\"]")}, 11, "reference.q", "a list of 3");
  expect_bad({at_line(11, "parameters.A", "strong")}, 11, "parameters.A", "a finite number");
}

TEST(ScenarioOverrides, AValueOutOfRangeIsReportedAtTheOverride) {
  expect_bad({at_line(12, "faults[0].fraction", "1.5")}, 12, "faults[0].fraction", "in [0, 1]");
  expect_bad({at_line(12, "faults[0].joint", "4")}, 12, "faults[0].joint", "from 1 to 3");
  expect_bad({at_line(12, "sensors.noise.q", "-1e-5")}, 12, "sensors.noise.q", ">= 0");
  expect_bad({at_line(12, "robot.modules[2].link.mass", "-0.9")}, 12, "robot.modules[2].link.mass", "> 0");
  expect_bad({at_line(12, "robot.modules[0].link.inertia", "[1, 1, 5, 0, 0, 0]")}, 12, "robot.modules[0].link.inertia",
             "triangle inequality");
  // A gain is checked when the run is built, still at the override.
  expect_bad({at_line(2, "controller.type", "pid_smc"), at_line(12, "controller.gains.k_switch", "-5")}, 12,
             "controller.gains.k_switch", ">= 0");
}

TEST(ScenarioOverrides, AnIndexPastTheEndOrAPathThroughAScalarIsAnError) {
  expect_bad({at_line(13, "faults[1].at", "0.5")}, 13, "faults[1].at", "it has 1");
  expect_bad({at_line(13, "robot.modules[3].link.mass", "1")}, 13, "robot.modules[3].link.mass", "it has 3");
  expect_bad({at_line(13, "initial_state.q[0]", "1")}, 13, "initial_state.q[0]", "not given");
  expect_bad({at_line(13, "simulation.duration.x", "1")}, 13, "simulation.duration.x", "the value 2.0");
  expect_bad({at_line(13, "faults.at", "1")}, 13, "faults.at", "index it: faults[0]");
  expect_bad({at_line(13, "controller[0]", "1")}, 13, "controller[0]", "is a map");
  for (const char* path : {"", "faults[x].at", "faults[0]at", "a..b", ".a", "a.", "faults[0", "a b"})
    expect_bad({at_line(13, path, "1")}, 13, path, "a key path like");
}

TEST(ScenarioOverrides, AProblemTheOverridesCauseElsewhereIsReportedAtThem) {
  // 2 s is not a whole number of 0.3 s periods: simulation.duration is the key in trouble.
  try {
    (void)load({at_line(14, "simulation.control_period", "0.3")});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    mrm::test_support::expect_input_error(e, "campaign.yaml", 14, "simulation.duration", "a whole number");
    EXPECT_NE(e.expected().find("simulation.control_period = 0.3"), std::string::npos) << e.what();
    EXPECT_NE(e.expected().find(kBase + ":6"), std::string::npos) << e.what();
  }
}

TEST(ScenarioOverrides, FromTextRelativeToADirectory) {
  const std::string text =
      "{\"robot\": \"robots/mrm3_viscous.yaml\", \"simulation\": {\"duration\": 0.01},"
      " \"controller\": {\"type\": \"pid_smc\"}}";  // JSON is YAML
  const mrm::Scenario s = mrm::load_scenario_text(text, "drawn.json", MRM_FIXTURES_DIR,
                                                  {at_line(1, "robot.modules[1].motor.gear_ratio", "50")});
  EXPECT_EQ(s.file, "drawn.json");
  EXPECT_EQ(s.model.name, "mrm3_viscous");
  EXPECT_EQ(s.model.modules[1].gear_ratio, 50.0);
  try {
    (void)mrm::load_scenario_text("robot: nowhere.yaml\nsimulation: {duration: 1}\ncontroller: {type: pid_smc}\n",
                                  "drawn.yaml", MRM_FIXTURES_DIR);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    mrm::test_support::expect_input_error(e, "drawn.yaml", 1, "robot", "neither");
  }
}
