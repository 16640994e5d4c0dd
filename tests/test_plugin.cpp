// Controllers from outside the library (type: plugin, mrm/controllers/joint_controller.h's plugin
// ABI): the example plugin (the pd_jtf law written in C) runs bitwise like the built-in pd_jtf; a
// plugin's gains are read against its schema with file, line and key; a library that is missing,
// of another ABI version or without a symbol is one clear InputError at `library`; a NaN command is
// that run's divergence with its reason; the resolved controller records the library.
#include <gtest/gtest.h>

#include <filesystem>

#include "input_error_checks.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/plugin_controller.hpp"
#include "mrm/simulation/run.hpp"
#include "temp_dir.hpp"

using namespace mrm;
using mrm::test_support::expect_input_error;
using mrm::test_support::TempDir;

namespace {

// The plugins sit in build/plugins (tests/CMakeLists.txt, examples/CMakeLists.txt), beside mrm-ftc.
std::string plugin(const std::string& name) {
  const std::string cli = MRM_CLI;
  return cli.substr(0, cli.rfind('/')) + "/plugins/lib" + name + ".so";
}

// The campaign fixtures' base scenario (mrm3, reference, disturbance, a fault slot), 0.3 s.
std::string scenario_with(const std::string& controller) {
  return "robot: " + MRM_FIXTURES_DIR +
         "/robots/mrm3_viscous.yaml\n"
         "simulation: { duration: 0.3, control_period: 1.0e-4, integrator: rk4, substeps: 1 }\n"
         "reference:\n  q: [\"0.6*sin(1.5*t)\", \"0.5*(cos(2*t) - 1)\", \"0.6*sin(2*t) - 0.4*sin(t)\"]\n"
         "disturbance: { side: motor, torque: [\"0.3*sin(t)\", \"0.3*sin(t)\", \"0.2*cos(t)\"] }\n"
         "faults:\n  - { type: loss_of_effectiveness, joint: 2, at: 0.1, fraction: 0.5 }\n"
         "controller:\n" +
         controller;
}

Scenario load(const std::string& controller) {
  return load_scenario_text(scenario_with(controller), "scenario.yaml", ".");
}

RunSummary run(const std::string& controller) { return make_simulator(load(controller))->run(); }

// The InputError that building the scenario's controller throws (loading or building).
InputError error_of(const std::string& controller) {
  try {
    (void)make_simulator(load(controller));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << controller;
  return InputError("", 0, "", "");
}

}  // namespace

TEST(Plugin, ExamplePluginRunsBitwiseLikeTheBuiltInPdJtf) {
  const RunSummary builtin = run("  type: pd_jtf\n  gains: { kp: 400, kd: 40 }\n");
  const RunSummary plug = run("  type: plugin\n  library: " + plugin("mrm_example_pd_torque_feedback") +
                              "\n  name: pd_tf\n  gains: { kp: 400, kd: 40 }\n");
  ASSERT_FALSE(builtin.diverged);
  ASSERT_FALSE(plug.diverged);
  ASSERT_EQ(plug.dof(), 3);
  EXPECT_EQ(plug.rmse_total, builtin.rmse_total);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(plug.joints[i].rmse, builtin.joints[i].rmse) << i;
    EXPECT_EQ(plug.joints[i].max_abs_tau, builtin.joints[i].max_abs_tau) << i;
  }
  // Other gains, another run: the plugin does receive the scenario's gains.
  const RunSummary other = run("  type: plugin\n  library: " + plugin("mrm_example_pd_torque_feedback") +
                               "\n  gains: { kp: 100, kd: 20 }\n");
  EXPECT_NE(other.rmse_total, plug.rmse_total);
}

TEST(Plugin, PerJointGainsAndDefaultsFromTheSchema) {
  const std::string lib = plugin("mrm_test_plugin");
  const Scenario s = load("  type: plugin\n  library: " + lib + "\n  name: mine\n  gains: { kp: [400, 500, 600] }\n");
  const ControllerSpec r = resolved_controller(s);
  EXPECT_EQ(r.type, "plugin");
  EXPECT_EQ(r.library, lib);
  EXPECT_EQ(r.name, "mine");
  EXPECT_EQ(r.library_sha256.size(), 64u);
  ASSERT_EQ(r.gains.size(), 4u);
  EXPECT_EQ(r.gains[0].name, "kp");
  EXPECT_EQ(r.gains[0].values, (std::vector<double>{400, 500, 600}));
  EXPECT_EQ(r.gains[1].name, "kd");
  EXPECT_EQ(r.gains[1].values, (std::vector<double>{60, 60, 60}));  // the schema's default
  // The resolved controller runs the same controller (simulate --from relies on it).
  EXPECT_EQ(make_simulator(s, r)->run().rmse_total, make_simulator(s)->run().rmse_total);
}

TEST(Plugin, LibraryPathIsRelativeToTheFileThatNamesIt) {
  TempDir dir("plugin");
  const std::string lib = plugin("mrm_example_pd_torque_feedback");
  std::filesystem::create_directories(dir.path() / "sub" / "plugins");
  std::filesystem::copy_file(lib, dir.path() / "sub" / "plugins" / "libpd.so");
  dir.write("sub/s.yaml", scenario_with("  type: plugin\n  library: plugins/libpd.so\n"));
  const Scenario s = load_scenario_file((dir.path() / "sub" / "s.yaml").string());
  EXPECT_EQ(s.controller.library, std::filesystem::absolute(dir.path() / "sub" / "plugins" / "libpd.so").string());
  EXPECT_FALSE(make_simulator(s)->run().diverged);
}

TEST(Plugin, BadLibrariesAreOneClearErrorAtTheLibraryKey) {
  // missing file
  InputError e = error_of("  type: plugin\n  library: /nonexistent/libnothere.so\n");
  expect_input_error(e, "scenario.yaml", 10, "controller.library", "loads");
  EXPECT_NE(std::string(e.what()).find("libnothere.so"), std::string::npos) << e.what();
  // not a shared library at all
  TempDir dir("plugin");
  dir.write("libjunk.so", "not an ELF file\n");
  e = error_of("  type: plugin\n  library: " + (dir.path() / "libjunk.so").string() + "\n");
  expect_input_error(e, "scenario.yaml", 10, "controller.library", "loads");
  // another ABI version
  e = error_of("  type: plugin\n  library: " + plugin("mrm_test_plugin_abi2") + "\n");
  expect_input_error(e, "scenario.yaml", 10, "controller.library", "ABI version 1");
  EXPECT_NE(std::string(e.what()).find("built for version 2"), std::string::npos) << e.what();
  // a missing symbol
  e = error_of("  type: plugin\n  library: " + plugin("mrm_test_plugin_noupdate") + "\n");
  expect_input_error(e, "scenario.yaml", 10, "controller.library", "does not export mrm_jc_plugin_update");
  // no library
  e = error_of("  type: plugin\n  gains: { kp: 1 }\n");
  expect_input_error(e, "scenario.yaml", 8, "controller.library", "missing");
  // library on a built-in controller
  e = error_of("  type: pd_jtf\n  library: " + plugin("mrm_test_plugin") + "\n");
  expect_input_error(e, "scenario.yaml", 10, "controller.library", "only for the plugin controller");
}

TEST(Plugin, GainProblemsComeBackWithFileLineAndKey) {
  const std::string lib = "  type: plugin\n  library: " + plugin("mrm_test_plugin") + "\n";
  // unknown gain: lists the schema's names
  InputError e = error_of(lib + "  gains:\n    kq: 1\n");
  expect_input_error(e, "scenario.yaml", 12, "controller.gains.kq", "kp, kd, nan_after, allocate");
  // out of the schema's range
  e = error_of(lib + "  gains:\n    kp: 2.0e6\n");
  expect_input_error(e, "scenario.yaml", 12, "controller.gains.kp", "a value in [0, 1000000] 1/s^2");
  // a per-joint list of the wrong length
  e = error_of(lib + "  gains:\n    kd: [1, 2]\n");
  expect_input_error(e, "scenario.yaml", 12, "controller.gains.kd", "a list of 3 numbers");
  // create() refuses a relation: reported at the overridden gain
  e = error_of(lib + "  gains:\n    kd: [10, 2000, 10]\n");
  expect_input_error(e, "scenario.yaml", 12, "controller.gains.kd", "kd <= kp");
  EXPECT_NE(std::string(e.what()).find("(joint 2)"), std::string::npos) << e.what();
  // options: the plugin has none
  e = error_of(lib + "  options:\n    switching: sign\n");
  expect_input_error(e, "scenario.yaml", 12, "controller.options.switching", "an option of the plugin test_pd");
  // preset paper: refused at the reader
  e = error_of(lib + "  preset: paper\n");
  expect_input_error(e, "scenario.yaml", 11, "controller.preset", "only preset default");
}

TEST(Plugin, NanCommandIsThatRunsDivergenceWithItsReason) {
  const RunSummary s =
      run("  type: plugin\n  library: " + plugin("mrm_test_plugin") + "\n  gains: { nan_after: 0.05 }\n");
  EXPECT_TRUE(s.diverged);
  EXPECT_EQ(s.diverged_cause, DivergenceCause::controller_non_finite);
  EXPECT_NEAR(s.diverged_at, 0.05, 2e-4);
  EXPECT_EQ(s.diverged_reason(), "the controller produced a non-finite command");
}

TEST(Plugin, DescribeReadsTheSchema) {
  const PluginDescription d = describe_plugin(plugin("mrm_test_plugin"), SourceLocation{"x", 1, "library"});
  EXPECT_EQ(d.name, "test_pd");
  ASSERT_EQ(d.gains.size(), 4u);
  EXPECT_EQ(d.gains[2].name, "nan_after");
  EXPECT_EQ(d.gains[2].default_value, 1.0e9);
  EXPECT_TRUE(std::isinf(d.gains[2].max));
  EXPECT_EQ(d.gains[0].max, 1.0e6);
}
