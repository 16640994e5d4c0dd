// Scenario file loader: the acceptance scenario loads unchanged, every key is read into
// mrm::Scenario, and every class of bad input is one InputError naming file, line, key and what
// was expected. Also checks each tests/fixtures/bad/*.yaml (used by tests/cli_bad_input.sh) fails
// as its header comment says.
#include <gtest/gtest.h>

#include "input_error_checks.hpp"
#include "temp_dir.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "mrm/core/input_error.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/io/scenario_file.hpp"

namespace fs = std::filesystem;
using mrm::InputError;

namespace {

const std::string kFixtures = MRM_FIXTURES_DIR;

// A scratch directory for this file's tests.
class TempDir : public mrm::test_support::TempDir {
 public:
  TempDir() : mrm::test_support::TempDir("mrm_scenario_file") {}
};

// A valid scenario on the shipped mrm3 (3 joints); line numbers in the comments.
std::string good_scenario() {
  return "robot: mrm3\n"                                        // 1
         "simulation:\n"                                        // 2
         "  duration: 0.01\n"                                   // 3
         "  control_period: 1.0e-4\n"                           // 4
         "initial_state:\n"                                     // 5
         "  q: [0.1, -0.2, 0.3]\n"                              // 6
         "controller:\n"                                        // 7
         "  type: open_loop\n"                                  // 8
         "  torque: [\"0.05*sin(3*t)\", \"0\", \"0.01*t\"]\n";  // 9
}

using mrm::test_support::replace;

void expect_error(const InputError& e, const std::string& file, int line, const std::string& key,
                  const std::string& word) {
  mrm::test_support::expect_input_error(e, file, line, key, word);
}

int run_cli(const std::string& args) {
  const std::string cmd = std::string(MRM_CLI) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// `validate` and `simulate` agree on what is valid: for a file the loader rejects, both exit
// with 2, and simulate leaves no output directory and nothing else in `dir`.
void expect_cli_rejects(const std::string& path, const fs::path& dir) {
  const auto listing = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> before = listing();
  const int validated = run_cli("validate '" + path + "'");
  const int simulated = run_cli("simulate '" + path + "' --out '" + (dir / "out").string() + "'");
  EXPECT_EQ(validated, 2) << path;
  EXPECT_EQ(simulated, 2) << path;
  EXPECT_EQ(listing(), before) << "simulate left files beside " << path;
}

// Writes `text` as scenario.yaml in a fresh temp dir and expects the load to fail there, and
// the command line's validate and simulate to reject it too.
void expect_scenario_error(const std::string& text, int line, const std::string& key, const std::string& word) {
  TempDir dir;
  const std::string p = dir.write("scenario.yaml", text);
  try {
    (void)mrm::load_scenario_file(p);
    ADD_FAILURE() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    expect_error(e, p, line, key, word);
  }
  expect_cli_rejects(p, dir.path());
}

mrm::Scenario load_text(const std::string& text) {
  TempDir dir;
  return mrm::load_scenario_file(dir.write("scenario.yaml", text));
}

}  // namespace

TEST(ScenarioFile, AcceptanceScenarioLoads) {
  const std::string path = kFixtures + "/open_loop_viscous.yaml";
  const mrm::Scenario s = mrm::load_scenario_file(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.robot_source, "robots/mrm3_viscous.yaml");
  EXPECT_EQ(s.model.name, "mrm3_viscous");
  EXPECT_EQ(s.model.dof(), 3);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 0.5);
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 1.0e-4);
  EXPECT_EQ(s.simulation.integrator, mrm::Integrator::rk4);
  EXPECT_EQ(s.simulation.substeps, 1);
  EXPECT_DOUBLE_EQ(s.simulation.max_speed, 1.0e3);
  EXPECT_TRUE(s.initial_state.given);
  EXPECT_EQ(s.initial_state.q, (std::vector<double>{0.1, -0.2, 0.3}));
  EXPECT_EQ(s.initial_state.dq, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_FALSE(s.reference.given);
  EXPECT_FALSE(s.disturbance.given);
  EXPECT_TRUE(s.faults.empty());
  EXPECT_EQ(s.controller.type, "open_loop");
  EXPECT_EQ(s.controller.where.key, "controller.type");
  EXPECT_EQ(s.controller.where.line, 13);
  EXPECT_EQ(s.controller.where.file, path);
  EXPECT_EQ(s.controller.torque,
            (std::vector<std::string>{"0.05*sin(3*t)", "0.08*sin(2*t+1.5708)", "0.03*sin(5*t+0.5)"}));
  EXPECT_EQ(s.output.every, 10);
}

TEST(ScenarioFile, DefaultsAreTheDocumentedOnes) {
  const mrm::Scenario s = load_text(replace(good_scenario(), "  control_period: 1.0e-4\n", ""));
  EXPECT_EQ(s.model.name, "mrm3");
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 1e-4);
  EXPECT_EQ(s.simulation.integrator, mrm::Integrator::rk4);
  EXPECT_EQ(s.simulation.substeps, 1);
  EXPECT_DOUBLE_EQ(s.simulation.max_speed, 1e3);
  EXPECT_EQ(s.initial_state.dq, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(s.sensors.seed, 0u);
  EXPECT_EQ(s.sensors.encoder_counts_per_rev, 0);
  EXPECT_EQ(s.output.every, 1);
  const mrm::Scenario bare = load_text("robot: mrm3\nsimulation: {duration: 1}\ncontroller: {type: pid_smc}\n");
  EXPECT_FALSE(bare.initial_state.given);
  EXPECT_TRUE(bare.controller.torque.empty());
}

TEST(ScenarioFile, EveryKeyIsRead) {
  const std::string text =
      "robot: mrm3\n"                                                                        // 1
      "simulation:\n"                                                                        // 2
      "  duration: 2.5\n"                                                                    // 3
      "  control_period: 1.0e-3\n"                                                           // 4
      "  integrator: semi_implicit_euler\n"                                                  // 5
      "  substeps: 4\n"                                                                      // 6
      "  max_speed: 50\n"                                                                    // 7
      "initial_state: { q: [0, 0.1, 0.2], dq: [1, 2, 3] }\n"                                 // 8
      "reference:\n"                                                                         // 9
      "  q: [\"sin(t)\", \"0.5*cos(2*t)\", \"pi/4\"]\n"                                      // 10
      "  dq: [\"cos(t)\", \"-sin(2*t)\", \"0\"]\n"                                           // 11
      "  ddq: [\"-sin(t)\", \"-2*cos(2*t)\", 0]\n"                                           // 12
      "disturbance:\n"                                                                       // 13
      "  side: joint\n"                                                                      // 14
      "  torque: [\"0.1*sin(t)\", \"0.2*dtheta\", \"tau + theta1 + dtheta3\"]\n"             // 15
      "faults:\n"                                                                            // 16
      "  - { type: additive, joint: 1, at: 0.5, domain: acceleration, expr: \"sin(t)\" }\n"  // 17
      "  - { type: additive, joint: 2, at: 0.6, domain: torque, expr: \"0.1*tau\" }\n"       // 18
      "  - { type: loss_of_effectiveness, joint: 2, at: 1, fraction: 0.4 }\n"                // 19
      "  - { type: bias, joint: 3, at: 1.5, torque: -0.02 }\n"                               // 20
      "  - { type: torque_limits, joint: 1, at: 1.8, limits: [-0.2, 0.3] }\n"                // 21
      "  - { type: failure, joint: 3, at: 2 }\n"                                             // 22
      "sensors:\n"                                                                           // 23
      "  noise: { q: 1.0e-4, dq: 1.0e-3, tau_s: 0.01 }\n"                                    // 24
      "  seed: 18446744073709551615\n"                                                       // 25
      "  encoder_counts_per_rev: 4096\n"                                                     // 26
      "controller:\n"                                                                        // 27
      "  type: nn_itsmc\n"                                                                   // 28
      "  gains:\n"                                                                           // 29
      "    lambda: 5\n"                                                                      // 30
      "    k: [1, 2.5, 3]\n"                                                                 // 31
      "  options:\n"                                                                         // 32
      "    observer: false\n"                                                                // 33
      "    variant: fast\n"                                                                  // 34
      "    width: 0.5\n"                                                                     // 35
      "output: { every: 7 }\n";                                                              // 36
  TempDir dir;
  const std::string p = dir.write("scenario.yaml", text);
  const mrm::Scenario s = mrm::load_scenario_file(p);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 2.5);
  EXPECT_DOUBLE_EQ(s.simulation.control_period, 1e-3);
  EXPECT_EQ(s.simulation.integrator, mrm::Integrator::semi_implicit_euler);
  EXPECT_EQ(s.simulation.substeps, 4);
  EXPECT_DOUBLE_EQ(s.simulation.max_speed, 50);
  EXPECT_EQ(s.initial_state.dq, (std::vector<double>{1, 2, 3}));
  ASSERT_TRUE(s.reference.given);
  EXPECT_EQ(s.reference.q[1], "0.5*cos(2*t)");
  EXPECT_EQ(s.reference.dq.size(), 3u);
  EXPECT_EQ(s.reference.ddq[2], "0");
  EXPECT_EQ(s.reference.where.line, 9);  // a block map reports the line of its key
  ASSERT_TRUE(s.disturbance.given);
  EXPECT_EQ(s.disturbance.side, mrm::DisturbanceSide::joint);
  EXPECT_EQ(s.disturbance.torque[2], "tau + theta1 + dtheta3");

  ASSERT_EQ(s.faults.size(), 6u);
  const auto* add0 = std::get_if<mrm::AdditiveFault>(&s.faults[0].kind);
  ASSERT_NE(add0, nullptr);
  EXPECT_EQ(s.faults[0].joint, 0);
  EXPECT_DOUBLE_EQ(s.faults[0].at, 0.5);
  EXPECT_EQ(add0->domain, mrm::FaultDomain::acceleration);
  EXPECT_EQ(add0->expr, "sin(t)");
  EXPECT_EQ(s.faults[0].where.line, 17);
  EXPECT_EQ(s.faults[0].where.key, "faults[0]");
  ASSERT_TRUE(std::holds_alternative<mrm::AdditiveFault>(s.faults[1].kind));
  EXPECT_EQ(std::get<mrm::AdditiveFault>(s.faults[1].kind).domain, mrm::FaultDomain::torque);
  ASSERT_TRUE(std::holds_alternative<mrm::LossOfEffectiveness>(s.faults[2].kind));
  EXPECT_DOUBLE_EQ(std::get<mrm::LossOfEffectiveness>(s.faults[2].kind).fraction, 0.4);
  ASSERT_TRUE(std::holds_alternative<mrm::BiasFault>(s.faults[3].kind));
  EXPECT_EQ(s.faults[3].joint, 2);
  EXPECT_DOUBLE_EQ(std::get<mrm::BiasFault>(s.faults[3].kind).torque, -0.02);
  ASSERT_TRUE(std::holds_alternative<mrm::TorqueLimitsFault>(s.faults[4].kind));
  EXPECT_DOUBLE_EQ(std::get<mrm::TorqueLimitsFault>(s.faults[4].kind).limit_min, -0.2);
  EXPECT_DOUBLE_EQ(std::get<mrm::TorqueLimitsFault>(s.faults[4].kind).limit_max, 0.3);
  EXPECT_TRUE(std::holds_alternative<mrm::ActuatorFailure>(s.faults[5].kind));

  EXPECT_DOUBLE_EQ(s.sensors.q_noise_std, 1e-4);
  EXPECT_DOUBLE_EQ(s.sensors.dq_noise_std, 1e-3);
  EXPECT_DOUBLE_EQ(s.sensors.tau_s_noise_std, 0.01);
  EXPECT_EQ(s.sensors.seed, 18446744073709551615ull);
  EXPECT_EQ(s.sensors.encoder_counts_per_rev, 4096);

  EXPECT_EQ(s.controller.type, "nn_itsmc");
  EXPECT_EQ(s.controller.where.line, 28);
  ASSERT_EQ(s.controller.gains.size(), 2u);
  EXPECT_EQ(s.controller.gains[0].name, "lambda");
  EXPECT_EQ(s.controller.gains[0].values, (std::vector<double>{5}));
  EXPECT_EQ(s.controller.gains[0].where.key, "controller.gains.lambda");
  EXPECT_EQ(s.controller.gains[0].where.line, 30);
  EXPECT_EQ(s.controller.gains[0].where.file, p);
  EXPECT_EQ(s.controller.gains[1].values, (std::vector<double>{1, 2.5, 3}));
  EXPECT_EQ(s.controller.gains[1].where.line, 31);
  ASSERT_EQ(s.controller.options.size(), 3u);
  EXPECT_EQ(s.controller.options[0].name, "observer");
  EXPECT_EQ(s.controller.options[0].value, "false");
  EXPECT_EQ(s.controller.options[1].value, "fast");
  EXPECT_EQ(s.controller.options[2].value, "0.5");
  EXPECT_EQ(s.controller.options[2].where.key, "controller.options.width");
  EXPECT_EQ(s.controller.options[2].where.line, 35);
  EXPECT_EQ(s.output.every, 7);
}

// ---- bad input, one class per test ----

TEST(ScenarioFileBad, MisspeltKey) {
  expect_scenario_error(replace(good_scenario(), "  duration: 0.01", "  duraton: 0.01"), 3, "simulation.duraton",
                        "did you mean \"duration\"");
  expect_scenario_error(good_scenario() + "ouput: {every: 2}\n", 10, "ouput", "unknown key");
  expect_scenario_error(replace(good_scenario(), "  type: open_loop", "  type: open_loop\n  gain: {k: 1}"), 9,
                        "controller.gain", "gains");
}

TEST(ScenarioFileBad, WrongType) {
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: fast"), 3, "simulation.duration",
                        "number");
  expect_scenario_error(replace(good_scenario(), "q: [0.1, -0.2, 0.3]", "q: {a: 1}"), 6, "initial_state.q", "list");
  expect_scenario_error(replace(good_scenario(), "  control_period: 1.0e-4\n", "  substeps: 2.5\n"), 4,
                        "simulation.substeps", "integer");
  expect_scenario_error(replace(good_scenario(), "  control_period: 1.0e-4\n", "  integrator: rk45\n"), 4,
                        "simulation.integrator", "rk4");
  expect_scenario_error("robot: [mrm3]\nsimulation: {duration: 1}\ncontroller: {type: x}\n", 1, "robot", "robot file");
  expect_scenario_error(good_scenario() + "faults: {type: failure}\n", 10, "faults", "list of faults");
  expect_scenario_error(good_scenario() + "output: {every: 0}\n", 10, "output.every", "from 1 to");
}

TEST(ScenarioFile, IncipientFaultsReadTheirRamp) {
  const mrm::Scenario s = mrm::load_scenario_text(
      good_scenario() +
          "faults:\n  - {type: loss_of_effectiveness, joint: 1, at: 0.2, fraction: 0.5, ramp: 0.3}\n"
          "  - {type: bias, joint: 2, at: 0, torque: 0.1, ramp: 1.5}\n  - {type: bias, joint: 3, at: 0, torque: 0.1}\n",
      "scenario.yaml", MRM_FIXTURES_DIR);
  EXPECT_EQ(std::get<mrm::LossOfEffectiveness>(s.faults[0].kind).ramp, 0.3);
  EXPECT_EQ(std::get<mrm::BiasFault>(s.faults[1].kind).ramp, 1.5);
  EXPECT_EQ(std::get<mrm::BiasFault>(s.faults[2].kind).ramp, 0.0);  // abrupt by default
}

TEST(ScenarioFileBad, NaN) {
  expect_scenario_error(replace(good_scenario(), "q: [0.1, -0.2, 0.3]", "q: [0.1, .NaN, 0.3]"), 6, "initial_state.q[1]",
                        "finite");
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: .inf"), 3, "simulation.duration",
                        "finite");
}

TEST(ScenarioFileBad, Ranges) {
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: -1"), 3, "simulation.duration", "> 0");
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: 0.01005"), 3, "simulation.duration",
                        "whole number");
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: 0.00005"), 3, "simulation.duration",
                        "whole number");
  expect_scenario_error(good_scenario() + "sensors: {noise: {q: -1}}\n", 10, "sensors.noise.q", ">= 0");
  expect_scenario_error(good_scenario() + "sensors: {seed: -3}\n", 10, "sensors.seed", "non-negative integer");
  expect_scenario_error(good_scenario() + "faults: [{type: loss_of_effectiveness, joint: 1, at: 0, fraction: 1.5}]\n",
                        10, "faults[0].fraction", "[0, 1]");
  expect_scenario_error(good_scenario() + "faults: [{type: failure, joint: 1, at: -1}]\n", 10, "faults[0].at", ">= 0");
  // An incipient fault's ramp (s) is >= 0, and only for the types that ramp in.
  expect_scenario_error(
      good_scenario() + "faults: [{type: loss_of_effectiveness, joint: 1, at: 0, fraction: 0.5, ramp: -0.1}]\n", 10,
      "faults[0].ramp", ">= 0");
  expect_scenario_error(good_scenario() + "faults: [{type: bias, joint: 1, at: 0, torque: 0.1, ramp: .inf}]\n", 10,
                        "faults[0].ramp", "finite");
  expect_scenario_error(good_scenario() + "faults: [{type: failure, joint: 1, at: 0, ramp: 0.2}]\n", 10,
                        "faults[0].ramp", "failure fault");
  expect_scenario_error(good_scenario() + "faults: [{type: torque_limits, joint: 1, at: 0, limits: [0.3, -0.2]}]\n", 10,
                        "faults[0].limits", "min < max");
}

TEST(ScenarioFileBad, ExpressionThatDoesNotParse) {
  expect_scenario_error(replace(good_scenario(), "\"0.01*t\"", "\"0.01*(t\""), 9, "controller.torque[2]",
                        "valid expression");
  expect_scenario_error(good_scenario() + "reference:\n  q:\n    - \"sin(t)\"\n    - \"cos(t)+\"\n    - \"0\"\n", 13,
                        "reference.q[1]", "valid expression");
}

TEST(ScenarioFileBad, TheMessageIsOneLineWhateverTheTextItQuotes) {
  // An expression with line breaks and a control character (YAML escapes in a quoted string).
  TempDir dir;
  const std::string p = dir.write("scenario.yaml", replace(good_scenario(), "\"0.01*t\"", "\"0.01*(t\\n\\r\\x01\""));
  try {
    (void)mrm::load_scenario_file(p);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find_first_of("\n\r\x01"), std::string::npos) << what;
    EXPECT_NE(what.find("0.01*(t\\n\\r\\x01"), std::string::npos) << what;
  }
}

TEST(ScenarioFileBad, ExpressionNamingAnUnknownVariable) {
  // theta is a plant variable, not allowed in a reference or an open-loop torque (only t)
  expect_scenario_error(replace(good_scenario(), "\"0\",", "\"theta\","), 9, "controller.torque[1]",
                        "valid expression of t");
  expect_scenario_error(good_scenario() + "disturbance:\n  side: motor\n  torque: [\"0\", \"0\", \"theta4\"]\n", 12,
                        "disturbance.torque[2]", "dtheta3");
  expect_scenario_error(
      good_scenario() + "faults:\n  - {type: additive, joint: 1, at: 0, domain: torque, expr: \"speed*2\"}\n", 11,
      "faults[0].expr", "valid expression");
}

TEST(ScenarioFileBad, ListOfTheWrongLength) {
  expect_scenario_error(replace(good_scenario(), "q: [0.1, -0.2, 0.3]", "q: [0.1, -0.2]"), 6, "initial_state.q",
                        "3 numbers, one per joint");
  expect_scenario_error(replace(good_scenario(), ", \"0.01*t\"]", "]"), 9, "controller.torque", "list of 3");
  expect_scenario_error(good_scenario() + "reference: {q: [\"0\", \"0\", \"0\", \"0\"]}\n", 10, "reference.q",
                        "got a list of 4");
}

TEST(ScenarioFileBad, FaultOnAJointThatDoesNotExist) {
  expect_scenario_error(good_scenario() + "faults:\n  - {type: failure, joint: 4, at: 0.1}\n", 11, "faults[0].joint",
                        "from 1 to 3");
  expect_scenario_error(good_scenario() + "faults:\n  - {type: failure, joint: 0, at: 0.1}\n", 11, "faults[0].joint",
                        "numbered from 1");
}

TEST(ScenarioFileBad, FaultKeyOfAnotherType) {
  expect_scenario_error(good_scenario() + "faults:\n  - {type: bias, joint: 1, at: 0.1, torque: 0.1, fraction: 0.2}\n",
                        11, "faults[0].fraction", "bias fault");
  expect_scenario_error(good_scenario() + "faults:\n  - {type: additive, joint: 1, at: 0.1, expr: \"1\"}\n", 11,
                        "faults[0].domain", "missing");
  expect_scenario_error(good_scenario() + "faults:\n  - {tpye: bias, joint: 1, at: 0.1}\n", 11, "faults[0].tpye",
                        "did you mean \"type\"");
}

TEST(ScenarioFileBad, SectionRules) {
  expect_scenario_error(good_scenario() + "reference:\n  q: [\"0\", \"0\", \"0\"]\n  ddq: [\"0\", \"0\", \"0\"]\n", 12,
                        "reference.ddq", "reference.dq");
  expect_scenario_error(good_scenario() + "disturbance:\n  torque: [\"0\", \"0\", \"0\"]\n", 10, "disturbance.side",
                        "missing");
  expect_scenario_error(replace(good_scenario(), "type: open_loop", "type: pid_smc"), 9, "controller.torque",
                        "only for the open_loop");
  expect_scenario_error(replace(good_scenario(), "  torque: [\"0.05*sin(3*t)\", \"0\", \"0.01*t\"]\n", ""), 7,
                        "controller.torque", "missing");
  expect_scenario_error(replace(good_scenario(),
                                "controller:\n  type: open_loop\n  torque: [\"0.05*sin(3*t)\", \"0\", "
                                "\"0.01*t\"]\n",
                                ""),
                        1, "controller", "missing");
  expect_scenario_error(replace(good_scenario(), "robot: mrm3\n", ""), 1, "robot", "missing");
  const std::string pid = replace(good_scenario(), "  torque: [\"0.05*sin(3*t)\", \"0\", \"0.01*t\"]\n", "");
  expect_scenario_error(replace(pid, "type: open_loop", "type: pid_smc\n  gains: {k: [1, nan]}"), 9,
                        "controller.gains.k[1]", "finite");
  expect_scenario_error(replace(pid, "type: open_loop", "type: pid_smc\n  options: {fast: [1]}"), 9,
                        "controller.options.fast", "single value");
}

// controller.preset: absent = default; paper; anything else, or a preset on open_loop (no
// gains), is an error at the preset's line.
TEST(ScenarioFile, ControllerPreset) {
  const std::string pid = "robot: mrm3\nsimulation: {duration: 1}\ncontroller:\n  type: pid_smc\n";
  EXPECT_EQ(load_text(pid).controller.preset, "default");
  EXPECT_EQ(load_text(pid + "  preset: default\n").controller.preset, "default");
  const mrm::Scenario paper = load_text(pid + "  preset: paper\n  gains: {kd: 5}\n");
  EXPECT_EQ(paper.controller.preset, "paper");
  ASSERT_EQ(paper.controller.gains.size(), 1u);
  EXPECT_EQ(paper.controller.where.key, "controller.type");
  expect_scenario_error(pid + "  preset: papr\n", 5, "controller.preset", "did you mean \"paper\"");
  expect_scenario_error(pid + "  preset: [paper]\n", 5, "controller.preset", "one of");
  expect_scenario_error(good_scenario() + "  preset: paper\n", 10, "controller.preset", "no preset for the open_loop");
  expect_scenario_error(pid + "  presets: paper\n", 5, "controller.presets", "did you mean \"preset\"");
}

TEST(ScenarioFileBad, ErrorsInTheRobotFileNameTheRobotFile) {
  TempDir dir;
  const std::string robot = dir.write("robots/arm.yaml", "name: arm\nmodules: []\n");
  const std::string p = dir.write("scenario.yaml", replace(good_scenario(), "robot: mrm3", "robot: robots/arm.yaml"));
  try {
    (void)mrm::load_scenario_file(p);
    FAIL();
  } catch (const InputError& e) {
    expect_error(e, fs::path(robot).lexically_normal().string(), 2, "modules", "non-empty");
  }
}

TEST(ScenarioFileBad, MissingRobotFile) {
  expect_scenario_error(replace(good_scenario(), "robot: mrm3", "robot: robots/none.yaml"), 1, "robot",
                        "shipped model name");
}

TEST(ScenarioFileBad, MissingScenarioFile) {
  try {
    (void)mrm::load_scenario_file("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    expect_error(e, "/nonexistent/scenario.yaml", 0, "", "no such file");
  }
}

TEST(ScenarioFileBad, BrokenYaml) {
  expect_scenario_error(replace(good_scenario(), "q: [0.1, -0.2, 0.3]", "q: [0.1, -0.2, 0.3\n  dq: [0, 0, 0]"), 7, "",
                        "valid YAML");
}

// yaml-cpp 0.7 never consumes a token that cannot start a node (a leading ','): its LoadAll() then
// collects null documents until memory runs out (found by fuzz_scenario_loader and
// fuzz_robot_loader; the inputs are in fuzz/corpus/). Each load runs in a child process that an
// alarm kills after 20 s, so that the old endless loop fails the test instead of hanging it.
TEST(ScenarioFileBad, ATokenThatCannotStartANodeIsAnErrorNotAnEndlessLoad) {
  const auto load_in_time = [](const std::string& text, bool robot) {
    ::alarm(20);
    try {
      if (robot)
        (void)mrm::parse_robot_yaml(text, "robot.yaml");
      else
        (void)mrm::load_scenario_text(text, "scenario.yaml", ".");
      std::_Exit(11);
    } catch (const InputError& e) {
      const std::string what = e.what();
      std::_Exit(what.find(":1: valid YAML (a node; got a token that cannot start one)") != std::string::npos ? 0 : 12);
    }
  };
  for (const std::string& text :
       {std::string(","), std::string(",obot: robots/mrm3_visco 1.0e!4\ninitial_ 2.0e-dq\n"), std::string(",\xfc")}) {
    SCOPED_TRACE(text);
    EXPECT_EXIT(load_in_time(text, false), ::testing::ExitedWithCode(0), "");
    EXPECT_EXIT(load_in_time(text, true), ::testing::ExitedWithCode(0), "");
  }
}

TEST(ScenarioFileBad, EmptyFile) {
  expect_scenario_error("", 0, "", "empty");
  expect_scenario_error("\n# nothing here\n", 0, "", "empty");
}

// ---- integers: each must fit the field that holds it (nothing is cut to fit) ----

TEST(ScenarioFileBad, IntegersOutsideTheirFieldsRange) {
  // output.every and simulation.substeps are int: 4294967297 would wrap to 1, 2147483648 to < 0.
  for (const char* v : {"4294967296", "4294967297", "2147483648", "9223372036854775808"})
    expect_scenario_error(good_scenario() + "output: {every: " + v + "}\n", 10, "output.every",
                          "an integer from 1 to 2147483647");
  expect_scenario_error(replace(good_scenario(), "  control_period: 1.0e-4\n", "  substeps: 2147483648\n"), 4,
                        "simulation.substeps", "from 1 to 2147483647");
  expect_scenario_error(good_scenario() + "sensors: {encoder_counts_per_rev: 9223372036854775808}\n", 10,
                        "sensors.encoder_counts_per_rev", "from 0 to 9223372036854775807");
  expect_scenario_error(good_scenario() + "sensors: {seed: 18446744073709551616}\n", 10, "sensors.seed",
                        "18446744073709551615");
  expect_scenario_error(good_scenario() + "faults: [{type: failure, joint: 4294967297, at: 0}]\n", 10,
                        "faults[0].joint", "from 1 to 3");
  expect_scenario_error(good_scenario() + "output: {every: 1e3}\n", 10, "output.every", "integer");
}

TEST(ScenarioFile, IntegersAtTheEndsOfTheirRangeLoad) {
  const mrm::Scenario s =
      load_text(good_scenario() +
                "sensors: {seed: 18446744073709551615, encoder_counts_per_rev: 9223372036854775807}\n"
                "output: {every: 2147483647}\n");
  EXPECT_EQ(s.output.every, 2147483647);
  EXPECT_EQ(s.sensors.encoder_counts_per_rev, 9223372036854775807L);
  EXPECT_EQ(load_text(replace(good_scenario(), "duration: 0.01",
                              "duration: 0.0001\n  substeps: 2147483647\n"
                              "  allow_long: true"))
                .simulation.substeps,
            2147483647);
}

// ---- timing: a run's length is bounded, and checked at load time ----

TEST(ScenarioFileBad, AbsurdTiming) {
  const std::string steps = "plant steps (duration / control_period x substeps)";
  // More plant steps than the counters and the time arithmetic can hold: an error even with allow_long.
  for (const char* d : {"1e16", "1e9", "1.0e300"})
    expect_scenario_error(
        replace(good_scenario(), "duration: 0.01", std::string("duration: ") + d + "\n  allow_long: true"), 3,
        "simulation.duration", "at most 1e+12 " + steps);
  // Periods too short to hold the reference's difference grid, down to a denormal.
  for (const char* p : {"5e-324", "1e-12", "9.9e-7"})
    expect_scenario_error(replace(good_scenario(), "control_period: 1.0e-4", std::string("control_period: ") + p), 4,
                          "simulation.control_period", "a number >= 1e-06 (s)");
  // Long runs need the opt-in: 1e9 periods, or 1e2 periods x 2e6 substeps.
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: 1e5"), 3, "simulation.duration",
                        "at most 1e+08 " + steps + " unless simulation.allow_long is true; got 1e+09");
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: 0.01\n  substeps: 2000000"), 3,
                        "simulation.duration", "allow_long");
  expect_scenario_error(replace(good_scenario(), "duration: 0.01", "duration: 1e5\n  allow_long: maybe"), 4,
                        "simulation.allow_long", "true or false");
}

TEST(ScenarioFile, LongRunsLoadWithTheOptIn) {
  // Exactly at the limit no opt-in is needed; beyond it allow_long: true is.
  EXPECT_EQ(load_text(replace(good_scenario(), "duration: 0.01", "duration: 1e4")).simulation.duration, 1e4);
  const mrm::Scenario s = load_text(replace(good_scenario(), "duration: 0.01", "duration: 1e5\n  allow_long: true"));
  EXPECT_TRUE(s.simulation.allow_long);
  EXPECT_EQ(s.simulation.duration, 1e5);
  EXPECT_FALSE(load_text(good_scenario()).simulation.allow_long);
  EXPECT_EQ(
      load_text(replace(good_scenario(), "control_period: 1.0e-4", "control_period: 1.0e-6")).simulation.control_period,
      1e-6);
}

// ---- expressions are pure: no assignment, no top-level comma ----

TEST(ScenarioFileBad, ExpressionsThatAssignOrListSeveralValues) {
  // A disturbance that writes theta2 would change what joint 2's expressions read.
  expect_scenario_error(good_scenario() + "disturbance:\n  side: motor\n  torque: [\"0*(theta2=1)\", \"0\", \"0\"]\n",
                        12, "disturbance.torque[0]", "assignment");
  expect_scenario_error(replace(good_scenario(), "\"0.01*t\"", "\"t=5\""), 9, "controller.torque[2]", "assignment");
  expect_scenario_error(replace(good_scenario(), "\"0.01*t\"", "\"t+=5\""), 9, "controller.torque[2]", "assignment");
  expect_scenario_error(good_scenario() + "reference: {q: [\"t\", \"(t=1)*0\", \"0\"]}\n", 10, "reference.q[1]",
                        "pure");
  expect_scenario_error(good_scenario() +
                            "faults:\n  - {type: additive, joint: 1, at: 0, domain: torque, expr: "
                            "\"dtheta1=0\"}\n",
                        11, "faults[0].expr", "assignment");
  expect_scenario_error(replace(good_scenario(), "\"0.01*t\"", "\"1,2\""), 9, "controller.torque[2]",
                        "a single value, not a list");
  expect_scenario_error(replace(good_scenario(), "\"0.01*t\"", "\"sin(t), cos(t)\""), 9, "controller.torque[2]",
                        "a single value");
}

TEST(ScenarioFile, ComparisonsAndFunctionArgumentsStayLegal) {
  const std::string e = "min(t, 2) + max(t, 1, 0) + (t <= 1) + (t >= 1) + (t != 1) + (t == 1) + (t < 1 ? 1 : 0)";
  const mrm::Scenario s = load_text(replace(good_scenario(), "\"0.01*t\"", "\"" + e + "\""));
  EXPECT_EQ(s.controller.torque[2], e);
}

// ---- loading cost and message length ----

// Writes text into a fresh file and returns the InputError its load throws.
InputError load_error(const TempDir& dir, const std::string& text) {
  const std::string p = dir.write("scenario.yaml", text);
  try {
    (void)mrm::load_scenario_file(p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError(p, 0, "", "");
}

TEST(ScenarioFileBad, LongKeysAndValuesAreCutInMessages) {
  TempDir dir;
  const std::string big(5'000'000, 'x');
  const auto expect_short = [](const InputError& e, const std::string& word) {
    mrm::test_support::expect_short_message(e.what(), word);
  };
  // (a key longer than 1024 characters must be explicit, "? KEY", in YAML)
  expect_short(
      load_error(dir, replace(good_scenario(), "  duration: 0.01", "  ? " + big + "\n  : 1\n  duration: 0.01")),
      "unknown key");
  expect_short(load_error(dir, good_scenario() + "output: {every: " + big + "}\n"), "integer");
  expect_short(load_error(dir, replace(good_scenario(), "  control_period: 1.0e-4\n", "  integrator: " + big + "\n")),
               "rk4");
  expect_short(load_error(dir, replace(good_scenario(), "\"0.01*t\"", "\"" + big + "\"")), "valid expression");
  expect_short(load_error(dir, replace(good_scenario(), "\"0.01*t\"", "\"t+" + big + "\"")), "valid expression");
  expect_short(load_error(dir, replace(good_scenario(), "robot: mrm3", "robot: " + big)), "robot file path");
  expect_short(load_error(dir, replace(good_scenario(), "type: open_loop", "type: " + big)), "open_loop");
}

// The "did you mean" search on an 8 MB word runs in a child process whose address space is
// capped at its current size + 256 MB: the whole edit-distance table it once built needs about
// 600 MB for a word this long (10 GB for 50 MB), the bounded search almost nothing.
TEST(ScenarioFileBad, SuggestionForAHugeWordNeedsNoMemoryInProportionToIt) {
#ifdef MRM_SANITIZED_BUILD
  GTEST_SKIP() << "sanitizers reserve far more address space than the cap";
#else
  TempDir dir;
  const std::string big(8'000'000, 'r');
  const std::string as_value =
      dir.write("value.yaml", replace(good_scenario(), "  control_period: 1.0e-4\n", "  integrator: " + big + "\n"));
  const std::string as_key =
      dir.write("key.yaml", replace(good_scenario(), "  duration: 0.01", "  ? " + big + "\n  : 1\n  duration: 0.01"));
  const auto load_capped = [](const std::string& path) {
    std::ifstream status("/proc/self/status");
    long vm_kb = 0;
    for (std::string l; std::getline(status, l);)
      if (l.rfind("VmSize:", 0) == 0) vm_kb = std::stol(l.substr(7));
    const rlim_t cap = static_cast<rlim_t>(vm_kb) * 1024 + (256ull << 20);
    const rlimit r{cap, cap};
    if (vm_kb == 0 || setrlimit(RLIMIT_AS, &r) != 0) std::_Exit(10);
    try {
      (void)mrm::load_scenario_file(path);
      std::_Exit(11);
    } catch (const InputError& e) {
      std::_Exit(std::string(e.what()).size() < 300 ? 0 : 12);
    } catch (const std::bad_alloc&) {
      std::_Exit(13);
    }
  };
  EXPECT_EXIT(load_capped(as_value), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(load_capped(as_key), ::testing::ExitedWithCode(0), "");
#endif
}

// 200k keys in controller.gains (and 200k controller options): the duplicate-key check once
// compared every key with every earlier one (2e10 comparisons per map: minutes); with a hash
// index the load is linear. This test runs under its own ctest TIMEOUT of 120 s
// (tests/CMakeLists.txt), which only a near-linear loader meets.
TEST(LoadScale, HugeGainAndOptionMapsLoadInLinearTime) {
  constexpr int kKeys = 200'000;
  std::string gains, options;
  gains.reserve(16 * kKeys);
  for (int i = 0; i < kKeys; ++i) gains += "    g" + std::to_string(i) + ": 1\n";
  for (int i = 0; i < kKeys; ++i) options += "    o" + std::to_string(i) + ": on\n";
  const std::string head = replace(good_scenario(), "type: open_loop", "type: pid_smc");
  const std::string pid = replace(head, "  torque: [\"0.05*sin(3*t)\", \"0\", \"0.01*t\"]\n", "");
  const mrm::Scenario s = load_text(pid + "  gains:\n" + gains + "  options:\n" + options);
  ASSERT_EQ(s.controller.gains.size(), static_cast<std::size_t>(kKeys));
  ASSERT_EQ(s.controller.options.size(), static_cast<std::size_t>(kKeys));
  EXPECT_EQ(s.controller.gains.back().name, "g" + std::to_string(kKeys - 1));
  // A duplicate as the very last key is still found, at its own line.
  TempDir dir;
  const InputError e = load_error(dir, pid + "  gains:\n" + gains + "    g0: 2\n");
  expect_error(e, (dir.path() / "scenario.yaml").string(), 10 + kKeys, "controller.gains.g0",
               "already given on line 10");
}

// Every tests/fixtures/bad/*.yaml scenario (the CLI script runs the same files) fails with the
// file, line, key and word its header comments give (# expect-file/-line/-key/-word: ...).
TEST(ScenarioFileBad, FixtureFilesFailAsDocumented) {
  const fs::path dir = fs::path(kFixtures) / "bad";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    std::string file = path, key, word;
    int line = 0;
    std::ifstream in(path);
    for (std::string l; std::getline(in, l) && l.rfind("#", 0) == 0;) {
      auto value = [&](const std::string& tag) -> std::optional<std::string> {
        if (l.rfind(tag, 0) != 0) return std::nullopt;
        std::string v = l.substr(tag.size());
        v.erase(0, v.find_first_not_of(' '));
        return v;
      };
      if (auto v = value("# expect-file:")) file = (dir / *v).lexically_normal().string();
      if (auto v = value("# expect-line:")) line = std::stoi(*v);
      if (auto v = value("# expect-key:")) key = *v;
      if (auto v = value("# expect-word:")) word = *v;
    }
    if (entry.path().filename() == "empty.yaml") word = "empty";
    ASSERT_FALSE(word.empty()) << "fixture without '# expect-word:'";
    try {
      (void)mrm::load_scenario_file(path);
      ADD_FAILURE() << "loaded without an error";
    } catch (const InputError& e) {
      expect_error(e, file, line, key, word);
      // the CLI script looks for the scenario's file name in the message
      EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(count, 22);
}
