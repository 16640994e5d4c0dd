// Robot file loader: the acceptance fixture and the shipped mrm3 model load with the documented
// numbers; every class of bad input is one InputError naming file, line, key and what was expected.
#include <gtest/gtest.h>

#include "input_error_checks.hpp"
#include "temp_dir.hpp"

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "mrm/core/input_error.hpp"
#include "mrm/io/robot_file.hpp"

namespace fs = std::filesystem;
using mrm::InputError;

namespace {

const std::string kFixtures = MRM_FIXTURES_DIR;

// A valid one-module robot; tests replace one line to break it.
std::string good_robot() {
  return "name: one\n"                                                                           // 1
         "gravity: [0, 0, -9.81]\n"                                                              // 2
         "rotor_coupling: true\n"                                                                // 3
         "modules:\n"                                                                            // 4
         "  - name: j1\n"                                                                        // 5
         "    joint: { axis: [0, 0, 1], origin: [0, 0, 0] }\n"                                   // 6
         "    link:\n"                                                                           // 7
         "      mass: 1.6\n"                                                                     // 8
         "      com: [0, 0, 0.06]\n"                                                             // 9
         "      inertia: [0.0035, 0.0035, 0.0020, 0, 0, 0]\n"                                    // 10
         "    motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }\n"  // 11
         "    friction: { viscous: 2.0e-4 }\n";                                                  // 12
}

using mrm::test_support::replace;

// Parses `text` expecting an InputError; returns it (or fails the test).
InputError parse_error(const std::string& text, const std::string& file = "bad.yaml") {
  try {
    (void)mrm::parse_robot_yaml(text, file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError(file, 0, "", "");
}

void expect_error(const InputError& e, int line, const std::string& key, const std::string& word,
                  const std::string& file = "bad.yaml") {
  mrm::test_support::expect_input_error(e, file, line, key, word);
}

// A scratch directory for this file's tests.
class TempDir : public mrm::test_support::TempDir {
 public:
  TempDir() : mrm::test_support::TempDir("mrm_robot_file") {}
};

}  // namespace

TEST(RobotFile, GoodTextParses) {
  const mrm::Model m = mrm::parse_robot_yaml(good_robot(), "good.yaml");
  EXPECT_EQ(m.name, "one");
  ASSERT_EQ(m.dof(), 1);
  EXPECT_DOUBLE_EQ(m.modules[0].friction.viscous, 2.0e-4);
  EXPECT_DOUBLE_EQ(m.modules[0].friction.coulomb, 0.0);
  EXPECT_DOUBLE_EQ(m.modules[0].friction.smoothing_velocity, 1e-3);  // documented default
}

TEST(RobotFile, AcceptanceFixtureLoads) {
  const mrm::Model m = mrm::load_robot_file(kFixtures + "/robots/mrm3_viscous.yaml");
  EXPECT_EQ(m.name, "mrm3_viscous");
  EXPECT_FALSE(m.rotor_coupling);
  ASSERT_EQ(m.dof(), 3);
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_EQ(m.modules[0].name, "j1");
  EXPECT_EQ(m.modules[1].origin, Eigen::Vector3d(0, 0, 0.12));
  EXPECT_EQ(m.modules[2].com, Eigen::Vector3d(0.125, 0, 0));
  for (const auto& mod : m.modules) {
    EXPECT_DOUBLE_EQ(mod.friction.viscous, 2.0e-4);
    EXPECT_DOUBLE_EQ(mod.friction.coulomb, 0.0);
    EXPECT_DOUBLE_EQ(mod.friction.stribeck, 0.0);
    EXPECT_DOUBLE_EQ(mod.rated_torque_min, -0.5);
    EXPECT_DOUBLE_EQ(mod.rated_torque_max, 0.5);
  }
}

TEST(RobotFile, ShippedMrm3ByNameMatchesTheBenchmarkArm) {
  const std::string scenario = kFixtures + "/open_loop_viscous.yaml";
  const std::string path = mrm::resolve_robot_path("mrm3", scenario, 2);
  EXPECT_EQ(fs::path(path).filename(), "mrm3.yaml");
  EXPECT_TRUE(fs::equivalent(path, fs::path(MRM_SOURCE_DIR) / "models" / "mrm3.yaml"));
  const mrm::Model m = mrm::load_robot_file(path);
  EXPECT_EQ(m.name, "mrm3");
  EXPECT_TRUE(m.rotor_coupling);
  EXPECT_EQ(m.gravity, Eigen::Vector3d(0, 0, -9.81));
  ASSERT_EQ(m.dof(), 3);

  const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
  const Eigen::Vector3d origins[3] = {{0, 0, 0}, {0, 0, 0.12}, {0.30, 0, 0}};
  const double masses[3] = {1.6, 1.2, 0.8};
  const Eigen::Vector3d coms[3] = {{0, 0, 0.06}, {0.15, 0, 0}, {0.125, 0, 0}};
  const Eigen::Vector3d inertias[3] = {{0.0035, 0.0035, 0.0020}, {0.0006, 0.0095, 0.0095}, {0.0003, 0.0045, 0.0045}};
  for (int i = 0; i < 3; ++i) {
    const mrm::JointModule& mod = m.modules[static_cast<std::size_t>(i)];
    SCOPED_TRACE(i);
    EXPECT_EQ(mod.axis, axes[i]);
    EXPECT_EQ(mod.origin, origins[i]);
    EXPECT_DOUBLE_EQ(mod.mass, masses[i]);
    EXPECT_EQ(mod.com, coms[i]);
    EXPECT_EQ(mod.inertia, Eigen::Matrix3d(inertias[i].asDiagonal()));
    EXPECT_DOUBLE_EQ(mod.rotor_inertia, 3.45e-5);
    EXPECT_DOUBLE_EQ(mod.gear_ratio, 101.0);
    EXPECT_DOUBLE_EQ(mod.rated_torque_min, -0.5);
    EXPECT_DOUBLE_EQ(mod.rated_torque_max, 0.5);
    EXPECT_DOUBLE_EQ(mod.friction.viscous, 2.0e-4);
    EXPECT_DOUBLE_EQ(mod.friction.coulomb, 4.0e-3);
    EXPECT_DOUBLE_EQ(mod.friction.stribeck, 2.0e-3);
    EXPECT_DOUBLE_EQ(mod.friction.stribeck_decay, 50.0);
    EXPECT_DOUBLE_EQ(mod.friction.smoothing_velocity, 1e-3);
  }
}

TEST(RobotFile, InertiaOffDiagonalElementsAreTensorElements) {
  const mrm::Model m = mrm::parse_robot_yaml(
      replace(good_robot(), "[0.0035, 0.0035, 0.0020, 0, 0, 0]", "[0.004, 0.005, 0.006, 0.0001, -0.0002, 0.0003]"),
      "good.yaml");
  Eigen::Matrix3d expect;
  expect << 0.004, 0.0001, -0.0002, 0.0001, 0.005, 0.0003, -0.0002, 0.0003, 0.006;
  EXPECT_EQ(m.modules[0].inertia, expect);
}

TEST(RobotFile, AxisNearlyUnitIsNormalized) {
  const mrm::Model m =
      mrm::parse_robot_yaml(replace(good_robot(), "axis: [0, 0, 1]", "axis: [0, 0.7071068, 0.7071068]"), "good.yaml");
  EXPECT_NEAR(m.modules[0].axis.norm(), 1.0, 1e-15);
}

TEST(RobotFile, ShippedModelsDirCanBeOverridden) {
  TempDir dir;
  dir.write("tiny.yaml", good_robot());
  ::setenv("MRM_MODELS_DIR", dir.path().c_str(), 1);
  EXPECT_EQ(mrm::shipped_models_dir(), dir.path().string());
  const std::string p = mrm::resolve_robot_path("tiny", "somewhere/scenario.yaml", 3);
  EXPECT_EQ(mrm::load_robot_file(p).name, "one");
  ::unsetenv("MRM_MODELS_DIR");
  EXPECT_NE(mrm::shipped_models_dir(), dir.path().string());
}

TEST(RobotFile, PathRelativeToTheScenarioWins) {
  TempDir dir;
  fs::create_directories(dir.path() / "robots");
  dir.write("robots/arm.yaml", good_robot());
  const std::string scen = (dir.path() / "scenario.yaml").string();
  EXPECT_TRUE(fs::equivalent(mrm::resolve_robot_path("robots/arm.yaml", scen, 1), dir.path() / "robots/arm.yaml"));
}

TEST(RobotFile, UnresolvableRobotNamesTheScenario) {
  try {
    (void)mrm::resolve_robot_path("no_such_arm", "dir/scenario.yaml", 4);
    FAIL();
  } catch (const InputError& e) {
    expect_error(e, 4, "robot", "shipped model name", "dir/scenario.yaml");
    EXPECT_NE(e.expected().find("mrm3"), std::string::npos) << e.what();  // lists the shipped models
  }
}

// ---- bad input, one class per test ----

TEST(RobotFileBad, MisspeltKey) {
  const InputError e = parse_error(replace(good_robot(), "      mass: 1.6", "      mas: 1.6"));
  expect_error(e, 8, "modules[0].link.mas", "unknown key");
  EXPECT_NE(e.expected().find("did you mean \"mass\""), std::string::npos) << e.what();
}

TEST(RobotFileBad, UnknownKeyAtEveryLevel) {
  expect_error(parse_error(good_robot() + "colour: red\n"), 13, "colour", "unknown key");
  expect_error(parse_error(replace(good_robot(), "  - name: j1", "  - name: j1\n    extra: 1")), 6, "modules[0].extra",
               "unknown key");
  expect_error(parse_error(replace(good_robot(), "origin: [0, 0, 0] }", "origin: [0, 0, 0], angle: 0 }")), 6,
               "modules[0].joint.angle", "unknown key");
  expect_error(parse_error(replace(good_robot(), "gear_ratio: 101,", "gear_ratio: 101, backlash: 0,")), 11,
               "modules[0].motor.backlash", "unknown key");
  expect_error(parse_error(replace(good_robot(), "viscous: 2.0e-4", "viscus: 2.0e-4")), 12,
               "modules[0].friction.viscus", "viscous");
}

TEST(RobotFileBad, DuplicateKey) {
  expect_error(parse_error(replace(good_robot(), "      mass: 1.6", "      mass: 1.6\n      mass: 1.7")), 9,
               "modules[0].link.mass", "once");
}

TEST(RobotFileBad, MissingRequiredKey) {
  expect_error(parse_error(replace(good_robot(), "      mass: 1.6\n", "")), 7, "modules[0].link.mass", "missing");
  expect_error(parse_error(replace(good_robot(), "name: one\n", "")), 1, "name", "missing");
}

TEST(RobotFileBad, WrongType) {
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: heavy")), 8, "modules[0].link.mass", "number");
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: \"1.6\"")), 8, "modules[0].link.mass", "quoted");
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: [1.6]")), 8, "modules[0].link.mass", "number");
  expect_error(parse_error(replace(good_robot(), "com: [0, 0, 0.06]", "com: {x: 0}")), 9, "modules[0].link.com",
               "list of 3");
  expect_error(parse_error(replace(good_robot(), "rotor_coupling: true", "rotor_coupling: 1")), 3, "rotor_coupling",
               "true or false");
  expect_error(parse_error(replace(good_robot(),
                                   "    link:\n      mass: 1.6\n      com: [0, 0, 0.06]\n"
                                   "      inertia: [0.0035, 0.0035, 0.0020, 0, 0, 0]\n",
                                   "    link: 5\n")),
               7, "modules[0].link", "map");
  expect_error(parse_error("name: x\nmodules: {a: 1}\n"), 2, "modules", "list");
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass:")), 8, "modules[0].link.mass", "got nothing");
}

TEST(RobotFileBad, NaNAndInfinity) {
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: .nan")), 8, "modules[0].link.mass", "finite");
  expect_error(parse_error(replace(good_robot(), "com: [0, 0, 0.06]", "com: [0, -.inf, 0.06]")), 9,
               "modules[0].link.com[1]", "finite");
  expect_error(parse_error(replace(good_robot(), "gravity: [0, 0, -9.81]", "gravity: [0, 0, nan]")), 2, "gravity[2]",
               "finite");
}

TEST(RobotFileBad, NonPositiveMass) {
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: -1.6")), 8, "modules[0].link.mass", "> 0");
  expect_error(parse_error(replace(good_robot(), "mass: 1.6", "mass: 0")), 8, "modules[0].link.mass", "> 0");
}

TEST(RobotFileBad, OtherRanges) {
  expect_error(parse_error(replace(good_robot(), "rotor_inertia: 3.45e-5", "rotor_inertia: 0")), 11,
               "modules[0].motor.rotor_inertia", "> 0");
  expect_error(parse_error(replace(good_robot(), "gear_ratio: 101", "gear_ratio: -101")), 11,
               "modules[0].motor.gear_ratio", "> 0");
  expect_error(parse_error(replace(good_robot(), "viscous: 2.0e-4", "viscous: -2.0e-4")), 12,
               "modules[0].friction.viscous", ">= 0");
  expect_error(parse_error(replace(good_robot(), "viscous: 2.0e-4", "smoothing_velocity: 0")), 12,
               "modules[0].friction.smoothing_velocity", "> 0");
}

TEST(RobotFileBad, InertiaNotPositiveDefinite) {
  expect_error(
      parse_error(replace(good_robot(), "[0.0035, 0.0035, 0.0020, 0, 0, 0]", "[0.0035, 0.0035, -0.002, 0, 0, 0]")), 10,
      "modules[0].link.inertia", "positive definite");
  // symmetric but indefinite through a large product of inertia
  expect_error(
      parse_error(replace(good_robot(), "[0.0035, 0.0035, 0.0020, 0, 0, 0]", "[0.001, 0.001, 0.001, 0.005, 0, 0]")), 10,
      "modules[0].link.inertia", "positive definite");
}

TEST(RobotFileBad, InertiaViolatesTriangleInequality) {
  expect_error(
      parse_error(replace(good_robot(), "[0.0035, 0.0035, 0.0020, 0, 0, 0]", "[0.001, 0.001, 0.003, 0, 0, 0]")), 10,
      "modules[0].link.inertia", "triangle");
}

TEST(RobotFileBad, InertiaWrongLength) {
  expect_error(parse_error(replace(good_robot(), "[0.0035, 0.0035, 0.0020, 0, 0, 0]", "[0.0035, 0.0035, 0.0020]")), 10,
               "modules[0].link.inertia", "6 numbers");
}

TEST(RobotFileBad, ZeroAxis) {
  expect_error(parse_error(replace(good_robot(), "axis: [0, 0, 1]", "axis: [0, 0, 0]")), 6, "modules[0].joint.axis",
               "non-zero");
}

TEST(RobotFileBad, AxisNotUnit) {
  expect_error(parse_error(replace(good_robot(), "axis: [0, 0, 1]", "axis: [0, 0, 2]")), 6, "modules[0].joint.axis",
               "unit vector");
}

TEST(RobotFileBad, ReversedLimits) {
  expect_error(parse_error(replace(good_robot(), "[-0.5, 0.5]", "[0.5, -0.5]")), 11, "modules[0].motor.torque_limits",
               "min < max");
  expect_error(parse_error(replace(good_robot(), "[-0.5, 0.5]", "[0.5, 0.5]")), 11, "modules[0].motor.torque_limits",
               "min < max");
  // min < 0 < max is not required
  EXPECT_NO_THROW((void)mrm::parse_robot_yaml(replace(good_robot(), "[-0.5, 0.5]", "[0.1, 0.5]"), "ok.yaml"));
}

TEST(RobotFileBad, ListOfTheWrongLength) {
  const InputError e = parse_error(replace(good_robot(), "com: [0, 0, 0.06]", "com: [0, 0.06]"));
  expect_error(e, 9, "modules[0].link.com", "3 numbers");
  EXPECT_NE(e.expected().find("got a list of 2"), std::string::npos) << e.what();
}

TEST(RobotFileBad, EmptyModuleList) { expect_error(parse_error("name: x\nmodules: []\n"), 2, "modules", "non-empty"); }

TEST(RobotFileBad, DuplicateModuleName) {
  const std::string two = good_robot() +
                          "  - name: j1\n    joint: { axis: [0, 1, 0] }\n"
                          "    link: { mass: 1, com: [0, 0, 0], inertia: [1, 1, 1, 0, 0, 0] }\n"
                          "    motor: { rotor_inertia: 1, gear_ratio: 1, torque_limits: [-1, 1] }\n";
  expect_error(parse_error(two), 13, "modules[1].name", "not used before");
}

// The same boolean words as controller options (bool_from_word), nothing else.
TEST(RobotFile, BooleansAreTheWordsOfEveryFile) {
  for (const char* yes : {"true", "True", "TRUE", "yes", "Yes", "on", "ON"})
    EXPECT_TRUE(mrm::parse_robot_yaml(
                    replace(good_robot(), "rotor_coupling: true", std::string("rotor_coupling: ") + yes), "ok.yaml")
                    .rotor_coupling)
        << yes;
  for (const char* no : {"false", "False", "no", "NO", "off", "Off"})
    EXPECT_FALSE(mrm::parse_robot_yaml(
                     replace(good_robot(), "rotor_coupling: true", std::string("rotor_coupling: ") + no), "ok.yaml")
                     .rotor_coupling)
        << no;
  for (const char* bad : {"1", "0", "y", "n", "\"true\"", "truee"})
    expect_error(parse_error(replace(good_robot(), "rotor_coupling: true", std::string("rotor_coupling: ") + bad)), 3,
                 "rotor_coupling", "true or false (or yes/no, on/off)");
}

TEST(RobotFileBad, LongNamesAndPathsAreCutInMessages) {
  const std::string big(5'000'000, 'x');
  const auto expect_short = [](const InputError& e, const std::string& fragment) {
    mrm::test_support::expect_short_message(e.what(), fragment);
  };
  const std::string module = "  - name: " + big +
                             "\n    joint: { axis: [0, 1, 0] }\n"
                             "    link: { mass: 1, com: [0, 0, 0], inertia: [1, 1, 1, 0, 0, 0] }\n"
                             "    motor: { rotor_inertia: 1, gear_ratio: 1, torque_limits: [-1, 1] }\n";
  expect_short(parse_error(good_robot() + module + module), "not used before");
  expect_short(parse_error(good_robot() + "? " + big + "\n: red\n"), "unknown key");  // explicit: > 1024 chars
  try {
    (void)mrm::resolve_robot_path(big, "dir/scenario.yaml", 4);
    ADD_FAILURE();
  } catch (const InputError& e) {
    expect_short(e, "shipped model name");
  }
}

TEST(RobotFileBad, MissingFile) {
  try {
    (void)mrm::load_robot_file("/nonexistent/dir/robot.yaml");
    FAIL();
  } catch (const InputError& e) {
    expect_error(e, 0, "", "no such file", "/nonexistent/dir/robot.yaml");
  }
}

TEST(RobotFileBad, BrokenYaml) {
  const InputError e = parse_error("name: x\nmodules: [ {name: j1\n  gravity: 3\n");
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_GT(e.line(), 0) << e.what();
  EXPECT_NE(e.expected().find("valid YAML"), std::string::npos) << e.what();
  expect_error(parse_error("name: x\n  gravity: 3\n"), 2, "", "valid YAML");
}

TEST(RobotFileBad, EmptyFile) {
  TempDir dir;
  const std::string p = dir.write("empty.yaml", "");
  try {
    (void)mrm::load_robot_file(p);
    FAIL();
  } catch (const InputError& e) {
    expect_error(e, 0, "", "empty", p);
  }
  expect_error(parse_error("# only a comment\n"), 0, "", "empty");
}

TEST(RobotFileBad, TopLevelNotAMap) {
  expect_error(parse_error("- 1\n- 2\n"), 1, "", "map");
  expect_error(parse_error("a: 1\n---\nb: 2\n"), 3, "", "single YAML document");
}
