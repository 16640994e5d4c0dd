// `parameters:` in a scenario: named constants that every expression of the file may use
// (reference, disturbance, additive faults, open-loop torques), with names that cannot shadow an
// expression variable or a built-in. The acceptance fixture campaign_base.yaml loads unchanged.
#include <gtest/gtest.h>

#include <string>

#include "input_error_checks.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

using mrm::InputError;
using mrm::test_support::replace;

namespace {

const std::string kFixtures = MRM_FIXTURES_DIR;

// Every kind of expression, each reading the parameters K and W (line numbers in the comments).
std::string with_parameters(const std::string& controller) {
  return "robot: mrm3\n"                                                                           // 1
         "parameters: {K: 0.05, W: 3}\n"                                                           // 2
         "simulation: {duration: 0.05}\n"                                                          // 3
         "reference: {q: [\"K*sin(W*t)\", \"0\", \"-K\"]}\n"                                       // 4
         "disturbance: {side: motor, torque: [\"K*sin(t) + theta\", \"0\", \"0\"]}\n"              // 5
         "faults: [{type: additive, joint: 2, at: 0.01, domain: torque, expr: \"K*cos(W*t)\"}]\n"  // 6
         + controller;                                                                             // 7
}
const std::string kPid = "controller: {type: pid_smc}\n";
const std::string kOpenLoop = "controller: {type: open_loop, torque: [\"K*sin(W*t)\", \"0\", \"W*0.01\"]}\n";

// The same scenario with the parameters written out as numbers.
std::string literal(std::string text) {
  text = replace(text, "parameters: {K: 0.05, W: 3}\n", "");
  for (std::size_t p; (p = text.find("K*")) != std::string::npos;) text.replace(p, 1, "0.05");
  for (std::size_t p; (p = text.find("-K")) != std::string::npos;) text.replace(p + 1, 1, "0.05");
  for (std::size_t p; (p = text.find("W*")) != std::string::npos;) text.replace(p, 1, "3");
  return text;
}

mrm::RunSummary run(const std::string& text) {
  return mrm::make_simulator(mrm::load_scenario_text(text, "scenario.yaml", "."))->run();
}

void expect_same(const mrm::RunSummary& a, const mrm::RunSummary& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  EXPECT_FALSE(a.diverged);
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].rmse, b.joints[j].rmse) << j;
    EXPECT_EQ(a.joints[j].max_abs_tau, b.joints[j].max_abs_tau) << j;
    EXPECT_EQ(a.joints[j].u_total_variation, b.joints[j].u_total_variation) << j;
  }
}

void expect_bad(const std::string& text, int line, const std::string& key, const std::string& word) {
  try {
    (void)mrm::load_scenario_text(text, "scenario.yaml", ".");
    ADD_FAILURE() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    mrm::test_support::expect_input_error(e, "scenario.yaml", line, key, word);
  }
}

}  // namespace

TEST(ScenarioParameters, AcceptanceCampaignBaseLoads) {
  const mrm::Scenario s = mrm::load_scenario_file(kFixtures + "/campaign_base.yaml");
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].name, "A");
  EXPECT_EQ(s.parameters[0].value, 0.3);
  EXPECT_EQ(s.parameters[1].name, "B");
  EXPECT_EQ(s.parameters[1].value, 0.2);
  EXPECT_EQ(s.disturbance.torque[1], "A*sin(t) - B*cos(t)^2");  // kept as written
  EXPECT_EQ(s.model.name, "mrm3_viscous");
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_NO_THROW((void)mrm::make_simulator(s));
}

TEST(ScenarioParameters, EveryExpressionSeesThemAsItsNumbers) {
  // Bitwise the same run as the file with the numbers written in: the parameters reach the
  // reference, the disturbance, the fault and the open-loop torques.
  expect_same(run(with_parameters(kPid)), run(literal(with_parameters(kPid))));
  expect_same(run(with_parameters(kOpenLoop)), run(literal(with_parameters(kOpenLoop))));
  // ...and their value matters.
  const mrm::RunSummary other = run(replace(with_parameters(kOpenLoop), "K: 0.05", "K: 0.07"));
  EXPECT_NE(other.joints[0].max_abs_tau, run(with_parameters(kOpenLoop)).joints[0].max_abs_tau);
}

TEST(ScenarioParameters, NamesCannotShadowVariablesOrBuiltins) {
  for (const char* name : {"t", "theta", "dtheta", "tau", "theta1", "dtheta3", "tau2", "theta12", "pi", "_e", "_pi",
                           "sin", "exp", "min", "sqrt"}) {
    SCOPED_TRACE(name);
    expect_bad(replace(with_parameters(kPid), "W: 3", std::string(name) + ": 3"), 2, std::string("parameters.") + name,
               "is an expression variable");
  }
  // Names that only look alike are fine.
  EXPECT_NO_THROW((void)mrm::load_scenario_text(
      replace(with_parameters(kPid), "W: 3}", "W: 3, theta_max: 1, tau0x: 2, T: 4}"), "scenario.yaml", "."));
}

TEST(ScenarioParameters, BadNamesAndValues) {
  expect_bad(replace(with_parameters(kPid), "W: 3", "2W: 3"), 2, "parameters.2W", "a parameter name");
  expect_bad(replace(with_parameters(kPid), "W: 3", "W-x: 3"), 2, "parameters.W-x", "a parameter name");
  expect_bad(replace(with_parameters(kPid), "W: 3", "W: fast"), 2, "parameters.W", "a finite number");
  expect_bad(replace(with_parameters(kPid), "W: 3", "W: .nan"), 2, "parameters.W", "a finite number");
  expect_bad(replace(with_parameters(kPid), "W: 3", "W: [3]"), 2, "parameters.W", "a finite number");
  expect_bad(replace(with_parameters(kPid), "parameters: {K: 0.05, W: 3}", "parameters: [K, W]"), 2, "parameters",
             "a map of named constants");
  // A name that is not a parameter is still an unknown variable.
  expect_bad(replace(with_parameters(kPid), "W: 3", "V: 3"), 4, "reference.q[0]", "unknown variable");
  expect_bad(replace(with_parameters(kPid), "W: 3", "V: 3"), 4, "reference.q[0]", "\"W\"");
}
