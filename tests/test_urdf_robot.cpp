// Robot files of the URDF form (src/io/urdf_robot.cpp): the acceptance fixtures (UR5, Panda) load
// unchanged with the numbers of their URDF; frames, axes and lumped inertias of a small URDF are
// the hand-computed ones; every class of bad URDF is one InputError naming the URDF file, the line
// and the element (and through the CLI: exit code 2, one line, no output).
// The dynamics of the shipped arms against MuJoCo's own URDF reader: tests/mujoco/test_mujoco_urdf.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "input_error_checks.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/robot_file.hpp"
#include "temp_dir.hpp"

using mrm::InputError;
using mrm::test_support::expect_input_error;
using mrm::test_support::replace;

namespace {

const std::string kRobots = std::string(MRM_FIXTURES_DIR) + "/robots/";

class TempDir : public mrm::test_support::TempDir {
 public:
  TempDir() : mrm::test_support::TempDir("mrm_urdf_robot") {}
};

using mrm::test_support::read_file;

// A small arm with what the fixtures leave out: a joint frame rotated by rpy, an axis along the
// joint's x, a fixed child with a point mass, a branch with a revolute joint (locked: off the
// chain), and a massless frame past the tip. Line numbers are used by the error tests.
std::string small_urdf() {
  return "<?xml version=\"1.0\"?>\n"                                                                              // 1
         "<robot name=\"small\">\n"                                                                               // 2
         "  <link name=\"base\"/>\n"                                                                              // 3
         "  <joint name=\"j1\" type=\"revolute\">\n"                                                              // 4
         "    <parent link=\"base\"/><child link=\"l1\"/>\n"                                                      // 5
         "    <origin xyz=\"0 0 0.1\" rpy=\"0 0 1.5707963267948966\"/>\n"                                         // 6
         "    <axis xyz=\"1 0 0\"/>\n"                                                                            // 7
         "    <limit effort=\"20\" lower=\"-3\" upper=\"3\" velocity=\"1\"/>\n"                                   // 8
         "    <dynamics damping=\"0.5\" friction=\"0.2\"/>\n"                                                     // 9
         "  </joint>\n"                                                                                           // 10
         "  <link name=\"l1\">\n"                                                                                 // 11
         "    <inertial><origin xyz=\"0.1 0 0\"/><mass value=\"2\"/>\n"                                           // 12
         "      <inertia ixx=\"0.001\" iyy=\"0.002\" izz=\"0.003\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"  // 13
         "  </link>\n"                                                                                            // 14
         "  <joint name=\"f1\" type=\"fixed\">\n"                                                                 // 15
         "    <parent link=\"l1\"/><child link=\"l1b\"/><origin xyz=\"0 0 0.2\"/>\n"                              // 16
         "  </joint>\n"                                                                                           // 17
         "  <link name=\"l1b\">\n"                                                                                // 18
         "    <inertial><mass value=\"1\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" "
         "iyz=\"0\"/></inertial>\n"                                                                               // 19
         "  </link>\n"                                                                                            // 20
         "  <joint name=\"j2\" type=\"continuous\">\n"                                                            // 21
         "    <parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"0.3 0 0\"/><axis xyz=\"0 0 1\"/>\n"          // 22
         "  </joint>\n"                                                                                           // 23
         "  <link name=\"l2\">\n"                                                                                 // 24
         "    <inertial><mass value=\"1\"/>\n"                                                                    // 25
         "      <inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"  // 26
         "  </link>\n"                                                                                            // 27
         "  <joint name=\"b\" type=\"revolute\">\n"                                                               // 28
         "    <parent link=\"l2\"/><child link=\"br\"/><origin xyz=\"0 0 0.5\"/><axis xyz=\"0 1 0\"/>\n"          // 29
         "    <limit effort=\"1\" velocity=\"1\"/>\n"                                                             // 30
         "  </joint>\n"                                                                                           // 31
         "  <link name=\"br\">\n"                                                                                 // 32
         "    <inertial><mass value=\"0.5\"/>\n"                                                                  // 33
         "      <inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"  // 34
         "  </link>\n"                                                                                            // 35
         "  <joint name=\"tcp_joint\" type=\"fixed\"><parent link=\"l2\"/><child link=\"tcp\"/></joint>\n"        // 36
         "  <link name=\"tcp\"/>\n"                                                                               // 37
         "</robot>\n";                                                                                            // 38
}

std::string small_robot(const std::string& extra = "") {
  return "name: small\n"                                                               // 1
         "urdf: small.urdf\n"                                                          // 2
         "tip_link: l2\n"                                                              // 3
         "motor: { rotor_inertia: 1.0e-5, gear_ratio: 50, torque_limits: [-1, 1] }\n"  // 4
         "friction: { viscous: 1.0e-4 }\n" +                                           // 5
         extra;
}

// Writes the URDF and the robot file into `dir` and loads the robot file.
mrm::Model load(const TempDir& dir, const std::string& urdf, const std::string& robot) {
  dir.write("small.urdf", urdf);
  return mrm::load_robot_file(dir.write("robot.yaml", robot));
}

InputError load_error(const TempDir& dir, const std::string& urdf, const std::string& robot) {
  try {
    (void)load(dir, urdf, robot);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

// An error in the URDF file of `dir`.
void expect_urdf_error(const TempDir& dir, const InputError& e, int line, const std::string& element,
                       const std::string& word) {
  expect_input_error(e, (dir.path() / "small.urdf").string(), line, element, word);
}

void expect_robot_error(const TempDir& dir, const InputError& e, int line, const std::string& key,
                        const std::string& word) {
  expect_input_error(e, (dir.path() / "robot.yaml").string(), line, key, word);
}

// small_urdf() with `from` replaced by `to` fails to load with an error at `line`, `element`.
void expect_broken_urdf(const std::string& from, const std::string& to, int line, const std::string& element,
                        const std::string& word, const std::string& robot = small_robot()) {
  TempDir dir;
  expect_urdf_error(dir, load_error(dir, replace(small_urdf(), from, to), robot), line, element, word);
}

}  // namespace

TEST(UrdfRobot, Ur5FixtureLoadsWithTheUrdfsNumbers) {
  const mrm::Model m = mrm::load_robot_file(kRobots + "ur5.yaml");
  ASSERT_EQ(m.dof(), 6);
  const char* names[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                         "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(m.modules[static_cast<std::size_t>(i)].name, names[i]);
  EXPECT_EQ(m.name, "ur5");
  EXPECT_TRUE(m.rotor_coupling);
  // shoulder_lift's frame is turned by pitch pi/2 (y stays y); elbow's origin (0, -0.1197, 0.425)
  // in it is (0.425, -0.1197, 0) in the base frame: the upper arm lies along x at q = 0.
  EXPECT_NEAR((m.modules[0].origin - Eigen::Vector3d(0, 0, 0.089159)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.modules[1].axis - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-11);
  EXPECT_NEAR((m.modules[2].origin - Eigen::Vector3d(0.425, -0.1197, 0)).norm(), 0.0, 1e-11);
  // upper arm COM 0.28 along the link's z, i.e. along base x; its inertia about x is the small one
  EXPECT_NEAR((m.modules[1].com - Eigen::Vector3d(0.28, 0, 0)).norm(), 0.0, 1e-11);
  EXPECT_NEAR(m.modules[1].inertia(0, 0), 0.0151074, 1e-12);
  EXPECT_NEAR(m.modules[1].inertia(2, 2), 0.22689067591, 1e-12);
  // the massless ee_link and tool0 add nothing to wrist_3
  EXPECT_DOUBLE_EQ(m.modules[5].mass, 0.1879);
  for (const auto& mod : m.modules) {
    EXPECT_EQ(mod.rotor_inertia, 3.45e-5);
    EXPECT_EQ(mod.gear_ratio, 101);
    EXPECT_EQ(mod.friction.viscous, 2.0e-4);
    EXPECT_EQ(mod.friction.coulomb, 4.0e-3);
  }
  EXPECT_EQ(m.modules[2].rated_torque_max, 2.0);   // shared motor
  EXPECT_EQ(m.modules[3].rated_torque_min, -0.5);  // joints.wrist_1_joint override
  EXPECT_EQ(m.modules[5].rated_torque_max, 0.5);
}

TEST(UrdfRobot, PandaFixtureCarriesHandAndFingersOnTheTip) {
  const mrm::Model m = mrm::load_robot_file(kRobots + "panda.yaml");
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.modules[6].name, "panda_joint7");
  EXPECT_FALSE(m.rotor_coupling);
  EXPECT_DOUBLE_EQ(m.modules[0].mass, 4.970684);
  EXPECT_NEAR(m.modules[6].mass, 0.735522 + 0.73 + 2 * 0.015, 1e-15);  // link 7, hand, both fingers
  EXPECT_EQ(m.modules[0].friction.coulomb, 0.0);
  // joint 2's frame is rolled by -pi/2: its z axis is the base's y
  EXPECT_NEAR((m.modules[1].axis - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.modules[2].origin - Eigen::Vector3d(0, 0, 0.316)).norm(), 0.0, 1e-15);
}

// Hand-computed: j1's frame is turned by yaw pi/2, so its axis x is the base's y, l1's COM
// (0.1, 0, 0) is at (0, 0.1, 0) and its diag(1, 2, 3) mE-3 inertia becomes diag(2, 1, 3) mE-3.
// l1b (1 kg point) sits 0.2 above j1: module 1 is 3 kg with COM (0, 0.2/3, 0.2/3), and the
// parallel-axis terms about it are Ixx = 0.3/9, Iyy = 0.24/9, Izz = 0.06/9, Iyz = 0.12/9.
// j2 sits at (0, 0.3, 0) from j1; its axis z stays z; the branch "br" (0.5 kg, 0.5 up) is locked
// and carried by module 2, the massless tcp adds nothing.
TEST(UrdfRobot, SmallArmFramesAndLumpingAreExact) {
  TempDir dir;
  const mrm::Model m = load(dir, small_urdf(), small_robot());
  ASSERT_EQ(m.dof(), 2);
  const auto& a = m.modules[0];
  const auto& b = m.modules[1];
  EXPECT_EQ(a.name, "j1");
  EXPECT_NEAR((a.axis - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((a.origin - Eigen::Vector3d(0, 0, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(a.mass, 3.0);
  EXPECT_NEAR((a.com - Eigen::Vector3d(0, 0.2 / 3, 0.2 / 3)).norm(), 0.0, 1e-15);
  Eigen::Matrix3d I;
  I << 0.002 + 0.3 / 9, 0, 0, 0, 0.001 + 0.24 / 9, 0.12 / 9, 0, 0.12 / 9, 0.003 + 0.06 / 9;
  EXPECT_NEAR((a.inertia - I).cwiseAbs().maxCoeff(), 0.0, 1e-15) << a.inertia;
  EXPECT_NEAR((b.origin - Eigen::Vector3d(0, 0.3, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.axis - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(b.mass, 1.5);
  EXPECT_NEAR((b.com - Eigen::Vector3d(0, 0, 0.5 / 3)).norm(), 0.0, 1e-15);
  // about the COM: 0.001 each + point masses 1 kg at -1/6 and 0.5 kg at 1/3 along z
  const double d = 1.0 * (0.5 / 3) * (0.5 / 3) + 0.5 * (1.0 / 3) * (1.0 / 3);
  EXPECT_NEAR(b.inertia(0, 0), 0.002 + d, 1e-15);
  EXPECT_NEAR(b.inertia(2, 2), 0.002, 1e-15);
  EXPECT_EQ(a.friction.viscous, 1.0e-4);  // <dynamics> ignored unless asked
  EXPECT_EQ(a.friction.coulomb, 0.0);
  EXPECT_EQ(a.rated_torque_max, 1.0);  // <limit effort> ignored unless asked
}

TEST(UrdfRobot, DefaultTipFollowsTheMovingBranchAndDefaultBaseIsTheRoot) {
  TempDir dir;
  // Without tip_link the chain goes on into the branch "b" (the only moving one).
  const mrm::Model m = load(dir, small_urdf(), replace(small_robot(), "tip_link: l2\n", ""));
  ASSERT_EQ(m.dof(), 3);
  EXPECT_EQ(m.modules[2].name, "b");
  EXPECT_DOUBLE_EQ(m.modules[1].mass, 1.0);
  // base_link: l1 makes j2 the first module, at l1's origin (in l1's rotated frame's axes: base y).
  const mrm::Model n = load(dir, small_urdf(), small_robot("base_link: l1\n"));
  ASSERT_EQ(n.dof(), 1);
  EXPECT_NEAR((n.modules[0].origin - Eigen::Vector3d(0.3, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(UrdfRobot, UrdfDynamicsAndEffortWhenAsked) {
  TempDir dir;
  const std::string urdf =
      replace(small_urdf(), "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><limit effort=\"5\" velocity=\"1\"/>");
  std::string robot =
      replace(small_robot("use_urdf_dynamics: true\nuse_urdf_effort: true\n"), "friction: { viscous: 1.0e-4 }\n", "");
  robot = replace(robot, ", torque_limits: [-1, 1]", "");
  const mrm::Model m = load(dir, urdf, robot);
  EXPECT_DOUBLE_EQ(m.modules[0].friction.viscous, 0.5 / 50);  // joint-side damping / gear ratio
  EXPECT_DOUBLE_EQ(m.modules[0].friction.coulomb, 0.2 / 50);
  EXPECT_EQ(m.modules[1].friction.viscous, 0.0);  // no <dynamics>
  EXPECT_DOUBLE_EQ(m.modules[0].rated_torque_max, 20.0 / 50);
  EXPECT_DOUBLE_EQ(m.modules[1].rated_torque_min, -5.0 / 50);
}

TEST(UrdfRobot, BalanceInertiaIsAnExplicitOption) {
  TempDir dir;
  const std::string urdf =
      replace(small_urdf(), "ixx=\"0.001\" iyy=\"0.002\" izz=\"0.003\"", "ixx=\"0.001\" iyy=\"0.001\" izz=\"0.003\"");
  const InputError e = load_error(dir, urdf, small_robot());
  expect_urdf_error(dir, e, 11, "link \"l1\"", "triangle inequality");
  EXPECT_NE(e.expected().find("balance_inertia: true"), std::string::npos) << e.what();
  const mrm::Model m = load(dir, urdf, small_robot("balance_inertia: true\n"));
  // the link's own part becomes its mean principal moment 0.005/3 about every axis
  EXPECT_NEAR(m.modules[0].inertia(0, 0), 0.005 / 3 + 0.3 / 9, 1e-15);
  EXPECT_NEAR(m.modules[0].inertia(2, 2), 0.005 / 3 + 0.06 / 9, 1e-15);
}

// ---- bad URDF input: the URDF file, the element's line and name, what is wrong ----

TEST(UrdfRobotBad, PrismaticJointOnTheChain) {
  const std::string text =
      replace(read_file(kRobots + "panda.yaml"), "tip_link: panda_hand", "tip_link: panda_leftfinger");
  try {
    (void)mrm::parse_robot_yaml(text, kRobots + "panda.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    expect_input_error(e, kRobots + "urdf/panda.urdf", 334, "joint \"panda_finger_joint1\"", "prismatic");
  }
}

TEST(UrdfRobotBad, TipLinkRequiredWhereTheTreeBranches) {
  const std::string text = replace(read_file(kRobots + "panda.yaml"), "tip_link: panda_hand\n", "");
  try {
    (void)mrm::parse_robot_yaml(text, kRobots + "panda.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    expect_input_error(e, kRobots + "panda.yaml", 4, "tip_link", "branches at link \"panda_hand\"");
  }
}

TEST(UrdfRobotBad, MimicJointOnTheChain) {
  expect_broken_urdf("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><mimic joint=\"j1\"/>", 21, "joint \"j2\"",
                     "mimic");
}

TEST(UrdfRobotBad, LockedJointThatMimicsAModule) {
  expect_broken_urdf("<limit effort=\"1\" velocity=\"1\"/>",
                     "<limit effort=\"1\" velocity=\"1\"/><mimic joint=\"j2\"/>", 28, "joint \"b\"", "would move");
}

TEST(UrdfRobotBad, MissingLink) {
  expect_broken_urdf("<child link=\"l2\"/>", "<child link=\"l9\"/>", 21, "joint \"j2\"", "l9");
}

TEST(UrdfRobotBad, Cycle) {
  expect_broken_urdf("  <link name=\"tcp\"/>\n",
                     "  <link name=\"tcp\"/>\n  <joint name=\"loop\" type=\"fixed\"><parent link=\"tcp\"/><child "
                     "link=\"l1\"/></joint>\n",
                     38, "joint \"loop\"", "cycle");
}

TEST(UrdfRobotBad, NoMovableJointOnTheChain) {
  expect_broken_urdf("", "", 24, "link \"l2\"", "none", small_robot("base_link: l2\n"));
}

TEST(UrdfRobotBad, ModuleWithoutMass) {
  TempDir dir;
  // l2 and the branch it carries, massless
  std::string urdf =
      replace(small_urdf(), "<mass value=\"1\"/>\n      <inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\"",
              "<mass value=\"0\"/>\n      <inertia ixx=\"0\" iyy=\"0\" izz=\"0\"");
  urdf = replace(urdf, "<mass value=\"0.5\"/>\n      <inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\"",
                 "<mass value=\"0\"/>\n      <inertia ixx=\"0\" iyy=\"0\" izz=\"0\"");
  const InputError e = load_error(dir, urdf, small_robot());
  expect_urdf_error(dir, e, 21, "joint \"j2\"", "mass 0");
  EXPECT_NE(e.expected().find("\"l2\""), std::string::npos) << e.what();
}

TEST(UrdfRobotBad, MasslessLinkWithInertia) {
  expect_broken_urdf("<mass value=\"1\"/>\n      <inertia", "<mass value=\"0\"/>\n      <inertia", 24, "link \"l2\"",
                     "mass 0");
}

TEST(UrdfRobotBad, NegativeMass) {
  expect_broken_urdf("<mass value=\"2\"/>", "<mass value=\"-2\"/>", 11, "link \"l1\"", ">= 0");
}

TEST(UrdfRobotBad, BrokenXmlAtItsLine) {
  TempDir dir;
  const InputError e =
      load_error(dir, replace(small_urdf(), "  </link>\n  <joint name=\"f1\"", "  <joint name=\"f1\""), small_robot());
  // TinyXML notices the missing </link> at the end of the file (line 37 of 37)
  expect_input_error(e, (dir.path() / "small.urdf").string(), 37, "", "XML");
}

TEST(UrdfRobotBad, RobotFileKeys) {
  TempDir dir;
  expect_robot_error(dir, load_error(dir, small_urdf(), replace(small_robot(), "urdf: small.urdf", "urdf: nope.urdf")),
                     2, "urdf", "existing URDF file");
  expect_robot_error(dir, load_error(dir, small_urdf(), replace(small_robot(), "tip_link: l2", "tip_link: l7")), 3,
                     "tip_link", "no link \"l7\"");
  expect_robot_error(dir, load_error(dir, small_urdf(), small_robot("joints:\n  j3: { motor: { gear_ratio: 2 } }\n")),
                     7, "joints.j3", "did you mean \"j1\"");
  expect_robot_error(dir, load_error(dir, small_urdf(), small_robot("joints:\n  b: { motor: { gear_ratio: 2 } }\n")), 7,
                     "joints.b", "revolute or continuous joint of the chain");
  expect_robot_error(dir, load_error(dir, small_urdf(), small_robot("modules: []\n")), 6, "modules", "not a key");
  expect_robot_error(dir, load_error(dir, small_urdf(), small_robot("use_urdf_dynamics: true\n")), 5,
                     "friction.viscous", "use_urdf_dynamics");
  expect_robot_error(dir, load_error(dir, small_urdf(), small_robot("use_urdf_effort: true\n")), 4,
                     "motor.torque_limits", "use_urdf_effort");
  expect_robot_error(dir, load_error(dir, small_urdf(), replace(small_robot(), "gear_ratio: 50, ", "")), 4,
                     "motor.gear_ratio", "missing");
  // effort asked for but a joint has none
  const InputError e =
      load_error(dir, small_urdf(), replace(small_robot("use_urdf_effort: true\n"), ", torque_limits: [-1, 1]", ""));
  expect_urdf_error(dir, e, 21, "joint \"j2\"", "<limit effort>");
}

// Hostile files are refused before urdfdom and TinyXML see them (issue 18, class 3): TinyXML
// parses recursively, and 100,000 nested elements overflowed the stack of `validate`.
TEST(UrdfRobotHostile, DeepNestingIsRefusedBeforeTheParser) {
  TempDir dir;
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  for (int i = 0; i < 100000; ++i) deep += "</a>";
  const InputError e =
      load_error(dir, replace(small_urdf(), "  <link name=\"tcp\"/>\n", "  " + deep + "\n"), small_robot());
  expect_urdf_error(dir, e, 37, "", "at most 100 nested elements");
  // 99 levels inside <robot> are still a URDF's business (urdfdom ignores unknown elements)
  std::string fine;
  for (int i = 0; i < 99; ++i) fine += "<a>";
  for (int i = 0; i < 99; ++i) fine += "</a>";
  EXPECT_NO_THROW((void)load(
      dir, replace(small_urdf(), "  <link name=\"tcp\"/>\n", "  <link name=\"tcp\"/>" + fine + "\n"), small_robot()));
}

TEST(UrdfRobotHostile, AFileOverTheSizeLimitIsNotRead) {
  TempDir dir;
  const std::string urdf = small_urdf();
  std::string big =
      urdf.substr(0, urdf.size() - 9) + "<!--" + std::string((std::size_t{64} << 20), 'x') + "-->\n</robot>\n";
  const InputError e = load_error(dir, big, small_robot());
  expect_urdf_error(dir, e, 0, "", "at most 64 MiB");
}

// Numbers urdfdom would drop without a word (issue 18, class 4): each is an error at its element's
// line naming the element and attribute (not the mass sum of the module it would leave massless).
TEST(UrdfRobotBad, NumbersThatAreNotWholeFiniteNumbers) {
  for (const std::string bad : {"nan", "inf", "-inf", "1.0abc", "", "1 2", "0x1"})
    expect_broken_urdf("<mass value=\"2\"/>", "<mass value=\"" + bad + "\"/>", 12, "link \"l1\"",
                       "<inertial><mass value>: a finite number (kg); got \"" + bad + "\"");
  expect_broken_urdf("ixx=\"0.001\" iyy=\"0.002\"", "ixx=\"nan\" iyy=\"0.002\"", 13, "link \"l1\"",
                     "<inertial><inertia ixx>: a finite number (kg m^2); got \"nan\"");
  expect_broken_urdf("<inertial><origin xyz=\"0.1 0 0\"/>", "<inertial><origin xyz=\"nan 0 0\"/>", 12, "link \"l1\"",
                     "<inertial><origin xyz>: 3 finite numbers");
  expect_broken_urdf("<inertial><origin xyz=\"0.1 0 0\"/>", "<inertial><origin xyz=\"0.1 0\"/>", 12, "link \"l1\"",
                     "<inertial><origin xyz>: 3 finite numbers");
  expect_broken_urdf("<origin xyz=\"0 0 0.1\" rpy=\"0 0 1.5707963267948966\"/>",
                     "<origin xyz=\"0 0 0.1\" rpy=\"0 inf 1.5707963267948966\"/>", 6, "joint \"j1\"", "<origin rpy>");
  expect_broken_urdf("<axis xyz=\"1 0 0\"/>", "<axis xyz=\"1 0 nan\"/>", 7, "joint \"j1\"", "<axis xyz>");
  expect_broken_urdf("<dynamics damping=\"0.5\"", "<dynamics damping=\"nan\"", 9, "joint \"j1\"", "<dynamics damping>");
  // what urdfdom reads as numbers still loads ('+' and exponents)
  TempDir dir;
  EXPECT_NO_THROW(
      (void)load(dir, replace(small_urdf(), "<mass value=\"2\"/>", "<mass value=\"+2.0e0\"/>"), small_robot()));
}

// Graphs that are not one tree are refused before urdfdom (which leaks the links of a cyclic or
// multiply parented graph when it refuses it), each at the joint or link that breaks the tree.
TEST(UrdfRobotBad, GraphsThatAreNotOneTree) {
  expect_broken_urdf("  <link name=\"tcp\"/>\n", "  <link name=\"tcp\"/>\n  <link name=\"l1\"/>\n", 38, "link \"l1\"",
                     "line 11 has a link of the same name");
  expect_broken_urdf("<joint name=\"f1\"", "<joint name=\"j1\"", 15, "joint \"j1\"", "line 4 has a joint");
  expect_broken_urdf("  <link name=\"tcp\"/>\n", "  <link name=\"tcp\"/>\n  <link name=\"lonely\"/>\n", 38,
                     "link \"lonely\"", "both the child of none");
  expect_broken_urdf("<parent link=\"l1\"/><child link=\"l2\"/>", "<parent link=\"l2\"/><child link=\"l2\"/>", 21,
                     "joint \"j2\"", "both link \"l2\"");
  expect_broken_urdf("<parent link=\"l1\"/><child link=\"l2\"/>", "<parent link=\"l1\"/>", 21, "joint \"j2\"",
                     "<child link=");
}

// Files that are not URDF are told so, without quoting their contents (issue 18, class 8).
TEST(UrdfRobotBad, NotXmlAndXacroAreNamedForWhatTheyAre) {
  {
    TempDir dir;
    const InputError e = load_error(dir, "secret: first line of a file\n", small_robot());
    expect_urdf_error(dir, e, 1, "", "not a URDF");
    EXPECT_EQ(std::string(e.what()).find("secret"), std::string::npos) << e.what();
  }
  {
    TempDir dir;
    // xmlns:xacro alone is no sign (the shipped arms, expanded by xacro, keep it); a macro is
    const InputError e = load_error(
        dir,
        replace(small_urdf(), "<robot name=\"small\">",
                "<robot name=\"small\" xmlns:xacro=\"http://x\">\n  <xacro:include filename=\"arm.xacro\"/>"),
        small_robot());
    expect_urdf_error(dir, e, 3, "", "xacro file");
  }
  {
    TempDir dir;
    dir.write("small.urdf.xacro", small_urdf());
    try {
      (void)mrm::load_robot_file(dir.write("robot.yaml", replace(small_robot(), "small.urdf", "small.urdf.xacro")));
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      expect_robot_error(dir, e, 2, "urdf", "xacro file");
    }
  }
  {
    TempDir dir;
    const InputError e = load_error(dir, "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"/>\n", small_robot());
    expect_urdf_error(dir, e, 2, "", "root element is <robot>; got <sdf>");
  }
}

// Through the command line: exit code 2, exactly one line on stderr naming the URDF file, nothing
// on stdout (export-mjcf would print the model there).
TEST(UrdfRobotBad, CommandLineExitCodeTwoAndNoOutput) {
  TempDir dir;
  dir.write("small.urdf", replace(small_urdf(), "type=\"continuous\"", "type=\"prismatic\""));
  const std::string robot = dir.write("robot.yaml", small_robot());
  const std::string out = (dir.path() / "out.txt").string(), err = (dir.path() / "err.txt").string();
  const int status = std::system((MRM_CLI + " export-mjcf " + robot + " > " + out + " 2> " + err).c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(read_file(out), "");
  const std::string message = read_file(err);
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_NE(message.find("small.urdf:21: joint \"j2\":"), std::string::npos) << message;
}

// The shipped arms (models/ur5.yaml, models/panda.yaml) load by name, and their scenarios run
// from the command line with the decentralized controllers. The bound is a sanity check that
// the arm is tracked at all (measured: 1e-7 to 3e-4 rad, docs/arms.md), not a tuned target.
TEST(UrdfRobot, ShippedArmScenariosRun) {
  for (const std::string arm : {"ur5", "panda"}) {
    SCOPED_TRACE(arm);
    const mrm::Model m = mrm::load_robot_file(mrm::resolve_robot_path(arm, MRM_SOURCE_DIR + "/scenarios/x.yaml", 1));
    EXPECT_EQ(m.dof(), arm == "ur5" ? 6 : 7);
    const std::string scenario = MRM_SOURCE_DIR + "/scenarios/" + arm + "_fault.yaml";
    for (const char* controller : {"nn_itsmc", "pid_smc", "nftsmc"}) {
      const int status =
          std::system((MRM_CLI + " validate " + scenario + " --controller " + controller + " > /dev/null").c_str());
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << controller;
    }
    TempDir dir;
    const std::string out = (dir.path() / "out").string();
    const int status = std::system((MRM_CLI + " simulate " + scenario + " --out " + out + " > /dev/null").c_str());
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 0);
    const std::string summary = read_file(out + "/summary.json");
    EXPECT_NE(summary.find("\"diverged\": false"), std::string::npos) << summary;
    std::size_t pos = 0;
    int joints = 0;
    while ((pos = summary.find("\"rmse_rad\": ", pos)) != std::string::npos) {
      pos += 12;
      EXPECT_LT(std::stod(summary.substr(pos)), 1e-2) << "joint " << joints + 1;
      ++joints;
    }
    EXPECT_EQ(joints, m.dof());
  }
}

// The URDF files are the published ones, unchanged: the shipped copies (models/urdf/) equal the
// test fixtures, and these equal the acceptance fixtures where those are beside the checkout.
TEST(UrdfRobot, UrdfCopiesAreUnchanged) {
  const std::string acceptance = MRM_SOURCE_DIR + "/../shared/acceptance/robots/";
  const bool have_acceptance = std::ifstream(acceptance + "urdf/panda.urdf").good();
  for (const std::string f :
       {"urdf/ur5_robot.urdf", "urdf/panda.urdf", "urdf/LICENSE.panda", "urdf/LICENSE.example-robot-data"}) {
    const std::string fixture = read_file(kRobots + f);
    EXPECT_FALSE(fixture.empty()) << f;
    EXPECT_EQ(read_file(MRM_SOURCE_DIR + "/models/" + f), fixture) << f;
    if (have_acceptance) {
      EXPECT_EQ(read_file(acceptance + f), fixture) << f;
    }
  }
  if (have_acceptance) {
    for (const std::string f : {"ur5.yaml", "panda.yaml"})
      EXPECT_EQ(read_file(acceptance + f), read_file(kRobots + f)) << f;
  }
  if (!have_acceptance) GTEST_SKIP() << "no ../shared/acceptance beside the checkout; compared the copies only";
}

// `mrm-ftc export-mjcf` takes URDF robots like any robot file (MuJoCo compiles the output and
// agrees with its own reading of the URDF: tests/mujoco/test_mujoco_urdf.cpp).
TEST(UrdfRobot, ExportMjcfCommandTakesUrdfRobots) {
  TempDir dir;
  for (const std::string arm : {"ur5", "panda"}) {
    const std::string out = (dir.path() / (arm + ".xml")).string();
    const int status =
        std::system((MRM_CLI + " export-mjcf " + MRM_SOURCE_DIR + "/models/" + arm + ".yaml > " + out).c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << arm;
    const std::string xml = read_file(out);
    EXPECT_EQ(xml.rfind("<mujoco model=\"" + arm + "\">", 0), 0u) << xml.substr(0, 200);
    std::size_t joints = 0;
    for (std::size_t p = xml.find("<joint name="); p != std::string::npos; p = xml.find("<joint name=", p + 1))
      ++joints;
    EXPECT_EQ(joints, arm == "ur5" ? 6u : 7u);
    EXPECT_NE(xml.find(arm == "ur5" ? "name=\"wrist_3_joint\"" : "name=\"panda_joint7\""), std::string::npos);
  }
}
