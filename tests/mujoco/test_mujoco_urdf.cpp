// URDF robots checked against an independent reader: MuJoCo's own URDF parser (mj_loadXML reads
// URDF) against OUR reading (src/io/urdf_robot.cpp: urdfdom, lumping, frame conversion) of the
// same file, for each shipped arm (tests/fixtures/robots/ur5.yaml, panda.yaml).
//
// Both read a COPY of the fixture URDF, made here, that differs only in what MuJoCo would do
// approximately or differently (see docs/mujoco_reference.md):
//  - every <inertial> is rewritten with principal axes (rpy) and a diagonal <inertia>: MuJoCo
//    2.2.2 diagonalizes full inertias only to ~1e-7 relative;
//  - joints that are not modules (past tip_link, e.g. the Panda's fingers) become fixed: ours
//    locks them at zero, MuJoCo would let them move; <mimic> goes with them;
//  - <visual> and <collision> are removed (no mesh files), and <mujoco><compiler
//    fusestatic="false"/></mujoco> keeps MuJoCo from fusing the fixed links approximately.
// A separate check shows the copy is the same robot for us: our models of the original and of
// the copy have the same mass matrix to round-off.
// MuJoCo's joints get armature I_m gamma^2 and damping gamma*viscous (the robot files' friction
// made viscous only, rotor_coupling false: what MuJoCo represents), and the motor-side command
// u enters as the joint-side force gamma*u (qfrc_applied; a URDF has no actuators).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../temp_dir.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/multibody/dynamics.hpp"
#include "mrm/multibody/model.hpp"
#include "mujoco_support.hpp"
#include "trajectory_compare.hpp"

namespace {

using mrm_mujoco::MjDataPtr;
using mrm_mujoco::MjModelPtr;
using mrm_mujoco_test::compare_trajectory;
using mrm_mujoco_test::Drive;
using mrm_mujoco_test::kDt;
using mrm_mujoco_test::TrajectoryDiff;

using mrm::test_support::read_file;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The value of attribute `name` in element text `e` ("" when absent).
std::string attribute(const std::string& e, const std::string& name) {
  std::smatch m;
  if (std::regex_search(e, m, std::regex("\\b" + name + "\\s*=\\s*\"([^\"]*)\""))) return m[1];
  return "";
}

Eigen::Vector3d triple(const std::string& text) {
  std::istringstream s(text);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  s >> v.x() >> v.y() >> v.z();
  return v;
}

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// One <inertial> element with principal axes: the same mass, COM and tensor.
std::string principal_inertial(const std::string& e) {
  std::smatch origin, inertia, mass;
  const bool has_origin = std::regex_search(e, origin, std::regex("<origin[^>]*>"));
  std::regex_search(e, inertia, std::regex("<inertia\\s[^>]*>"));
  std::regex_search(e, mass, std::regex("<mass\\s[^>]*>"));
  const std::string o = has_origin ? std::string(origin[0]) : std::string();
  const std::string in = inertia[0];
  const Eigen::Vector3d xyz = triple(attribute(o, "xyz")), rpy = triple(attribute(o, "rpy"));
  auto get = [&](const char* k) { return std::stod(attribute(in, k)); };
  Eigen::Matrix3d I;
  I << get("ixx"), get("ixy"), get("ixz"), get("ixy"), get("iyy"), get("iyz"), get("ixz"), get("iyz"), get("izz");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d V = es.eigenvectors();
  if (V.determinant() < 0.0) V.col(2) = -V.col(2);
  const Eigen::Matrix3d R = from_rpy(rpy) * V;
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);
  const Eigen::Vector3d d = es.eigenvalues();
  return "<inertial><origin xyz=\"" + num(xyz.x()) + " " + num(xyz.y()) + " " + num(xyz.z()) + "\" rpy=\"" +
         num(ypr[2]) + " " + num(ypr[1]) + " " + num(ypr[0]) + "\"/><mass value=\"" +
         attribute(std::string(mass[0]), "value") + "\"/><inertia ixx=\"" + num(d[0]) + "\" iyy=\"" + num(d[1]) +
         "\" izz=\"" + num(d[2]) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
}

// The copy described at the top of this file. `modules`: the URDF joints that are modules.
std::string mujoco_copy(std::string xml, const std::set<std::string>& modules) {
  xml = std::regex_replace(xml, std::regex("<visual[\\s\\S]*?</visual>"), "");
  xml = std::regex_replace(xml, std::regex("<collision[\\s\\S]*?</collision>"), "");
  xml = std::regex_replace(xml, std::regex("<mimic[^>]*>"), "");
  std::string out;
  const std::regex inertial("<inertial>[\\s\\S]*?</inertial>");
  std::sregex_iterator it(xml.begin(), xml.end(), inertial), end;
  std::size_t last = 0;
  for (; it != end; ++it) {
    out += xml.substr(last, static_cast<std::size_t>(it->position()) - last) + principal_inertial(it->str());
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  xml = out + xml.substr(last);
  // Joints that are not modules become fixed.
  out.clear();
  const std::regex joint("<joint\\s[^>]*type=\"(\\w+)\"[^>]*>");
  last = 0;
  for (std::sregex_iterator j(xml.begin(), xml.end(), joint); j != end; ++j) {
    std::string e = j->str();
    if (modules.count(attribute(e, "name")) == 0)
      e = std::regex_replace(e, std::regex("type=\"\\w+\""), "type=\"fixed\"");
    out += xml.substr(last, static_cast<std::size_t>(j->position()) - last) + e;
    last = static_cast<std::size_t>(j->position() + j->length());
  }
  xml = out + xml.substr(last);
  const std::size_t robot = xml.find('>', xml.find("<robot"));
  xml.insert(robot + 1,
             "\n<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\" balanceinertia=\"false\" "
             "inertiafromgeom=\"false\" angle=\"radian\"/></mujoco>\n");
  return xml;
}

// The fixture robot file with its friction made viscous only and rotor_coupling false (what
// MuJoCo represents), reading `urdf`.
std::string viscous_variant(std::string yaml, const std::string& urdf) {
  yaml = std::regex_replace(yaml, std::regex("\nurdf:[^\n]*"), "\nurdf: " + urdf);
  yaml = std::regex_replace(yaml, std::regex("\nrotor_coupling:[^\n]*"), "\nrotor_coupling: false");
  yaml = std::regex_replace(yaml, std::regex("\nfriction:[^\n]*"), "\nfriction: { viscous: 2.0e-4 }");
  return yaml;
}

// MuJoCo's reading of `xml` set up like export_mjcf's models: RK4 at kDt, the model's gravity,
// no contacts/limits/constraints, armature and damping from the model. Checks that MuJoCo's
// joints are the model's modules, in order, and that base_link is MuJoCo's world frame.
MjModelPtr mujoco_reading(const std::string& xml, const mrm::Model& model, const std::string& base_link) {
  std::string error;
  MjModelPtr m = mrm_mujoco::load_mjcf(xml, error);
  if (!m) {
    ADD_FAILURE() << error;
    return m;
  }
  m->opt.timestep = kDt;
  m->opt.integrator = mjINT_RK4;
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = model.gravity[k];
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_CONSTRAINT | mjDSBL_LIMIT | mjDSBL_FRICTIONLOSS;
  EXPECT_EQ(m->nv, model.dof());
  EXPECT_EQ(m->nq, model.dof());
  if (m->nv != model.dof()) return nullptr;
  for (int i = 0; i < model.dof(); ++i) {
    const auto& mod = model.modules[static_cast<std::size_t>(i)];
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, mod.name.c_str());
    EXPECT_EQ(j, i) << mod.name;
    EXPECT_EQ(m->jnt_type[i], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_dofadr[i], i);
    m->dof_armature[i] = mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio;
    m->dof_damping[i] = mod.gear_ratio * mod.friction.viscous;
    m->dof_frictionloss[i] = 0.0;
  }
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int b = mj_name2id(m.get(), mjOBJ_BODY, base_link.c_str());
  EXPECT_GE(b, 0) << base_link;
  if (b >= 0) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(d->xpos[3 * b + k], 0.0) << "base_link is not at MuJoCo's world origin";
    EXPECT_EQ(d->xquat[4 * b], 1.0) << "base_link is not parallel to MuJoCo's world frame";
  }
  return m;
}

// Link-side M(q) of our model (crba) at q.
Eigen::MatrixXd mass_matrix(const mrm::Model& model, const Eigen::VectorXd& q) {
  mrm::DynamicsData dd(model);
  mrm::forward_kinematics(model, dd, q);
  mrm::crba(model, dd);
  return dd.M;
}

struct Arm {
  const char* robot;      // fixture robot file
  const char* urdf;       // its URDF, relative to it
  const char* base_link;  // MuJoCo body of the model's base frame
};

void PrintTo(const Arm& arm, std::ostream* os) { *os << arm.robot; }

class UrdfArm : public ::testing::TestWithParam<Arm> {};

std::set<std::string> module_names(const mrm::Model& model) {
  std::set<std::string> s;
  for (const auto& m : model.modules) s.insert(m.name);
  return s;
}

// What both readers are given: the copy of the arm's URDF, and our model of it (the robot file's
// viscous variant).
struct ComparedArm {
  std::string copy;
  mrm::Model model;
};

ComparedArm compared_arm(const Arm& arm) {
  const std::string dir = std::string(MRM_FIXTURES_DIR) + "/robots/";
  const mrm::Model original = mrm::load_robot_file(dir + arm.robot);
  ComparedArm c;
  c.copy = mujoco_copy(read_file(dir + arm.urdf), module_names(original));
  mrm::test_support::TempDir tmp("mrm_urdf");
  tmp.write("copy.urdf", c.copy);
  c.model = mrm::parse_robot_yaml(viscous_variant(read_file(dir + arm.robot), "copy.urdf"),
                                  (tmp.path() / "robot.yaml").string());
  EXPECT_EQ(c.model.dof(), original.dof());
  EXPECT_FALSE(c.model.rotor_coupling);
  return c;
}

TEST_P(UrdfArm, OpenLoopTrajectoryAgreesWithMuJoCosReadingOfTheUrdf) {
  const Arm arm = GetParam();
  const auto [copy, model] = compared_arm(arm);
  const MjModelPtr m = mujoco_reading(copy, model, arm.base_link);
  ASSERT_TRUE(m);
  const int n = model.dof();
  Eigen::VectorXd q0 = mrm_bench::initial_q(n), dq0(n);
  for (int i = 0; i < n; ++i) dq0[i] = 1.5 * std::cos(1.0 + i);
  const TrajectoryDiff r =
      compare_trajectory(model, m.get(), q0, dq0, mrm::Integrator::rk4, mrm_mujoco_test::kSteps, Drive::joint_force);
  std::printf("[ MuJoCo   ] %s: max |q_ours - q_mujoco(URDF)| over 0.5 s RK4: %.3e rad, |dq| %.3e rad/s\n", arm.robot,
              r.max_q, r.max_dq);
  EXPECT_TRUE(r.ours_ok);
  EXPECT_EQ(r.mj_warnings, 0);
  EXPECT_LT(r.max_q, 1e-9) << "worst at t = " << r.at_t;
}

// The copy is the same robot for us: the fixture's URDF and the copy give the same mass
// matrix (principal axes and locked joints made fixed change nothing but round-off).
TEST_P(UrdfArm, CopyForMuJoCoIsTheSameRobot) {
  const Arm arm = GetParam();
  const std::string dir = std::string(MRM_FIXTURES_DIR) + "/robots/";
  const mrm::Model original = mrm::load_robot_file(dir + arm.robot);
  mrm::test_support::TempDir tmp("mrm_urdf");
  tmp.write("copy.urdf", mujoco_copy(read_file(dir + arm.urdf), module_names(original)));
  const std::string yaml =
      std::regex_replace(read_file(dir + arm.robot), std::regex("\nurdf:[^\n]*"), "\nurdf: copy.urdf");
  const mrm::Model copy = mrm::parse_robot_yaml(yaml, (tmp.path() / "robot.yaml").string());
  ASSERT_EQ(copy.dof(), original.dof());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  double worst = 0.0;
  for (int s = 0; s < 5; ++s) {
    Eigen::VectorXd q(original.dof());
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    const Eigen::MatrixXd a = mass_matrix(original, q), b = mass_matrix(copy, q);
    worst = std::max(worst, (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff());
  }
  std::printf("[ MuJoCo   ] %s: original vs copy, max relative mass-matrix difference %.3e\n", arm.robot, worst);
  EXPECT_LT(worst, 1e-12);
}

// export-mjcf works for URDF robots: MuJoCo compiles the export, and the export agrees with
// MuJoCo's own reading of the URDF (the same robot through two MuJoCo inputs).
TEST_P(UrdfArm, ExportedMjcfAgreesWithMuJoCosReadingOfTheUrdf) {
  const Arm arm = GetParam();
  const auto [copy, model] = compared_arm(arm);
  std::string error;
  const MjModelPtr exported = mrm_mujoco::load_mjcf(mrm::export_mjcf(model, kDt, "RK4"), error);
  ASSERT_TRUE(exported) << error;
  const MjModelPtr read = mujoco_reading(copy, model, arm.base_link);
  ASSERT_TRUE(read);
  MjDataPtr de(mj_makeData(exported.get())), dr(mj_makeData(read.get()));
  const int n = model.dof();
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  double worst = 0.0;
  for (int s = 0; s < 5; ++s) {
    for (int i = 0; i < n; ++i) de->qpos[i] = dr->qpos[i] = angle(rng);
    mj_forward(exported.get(), de.get());
    mj_forward(read.get(), dr.get());
    std::vector<mjtNum> Me(static_cast<std::size_t>(n * n)), Mr(Me.size());
    mj_fullM(exported.get(), Me.data(), de->qM);
    mj_fullM(read.get(), Mr.data(), dr->qM);
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < Me.size(); ++k) {
      scale = std::max(scale, std::abs(Mr[k]));
      diff = std::max(diff, std::abs(Me[k] - Mr[k]));
    }
    worst = std::max(worst, diff / scale);
  }
  std::printf("[ MuJoCo   ] %s: export-mjcf vs MuJoCo's URDF reading, max relative mass-matrix difference %.3e\n",
              arm.robot, worst);
  EXPECT_LT(worst, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ShippedArms, UrdfArm,
                         ::testing::Values(Arm{"ur5.yaml", "urdf/ur5_robot.urdf", "base_link"},
                                           Arm{"panda.yaml", "urdf/panda.urdf", "panda_link0"}),
                         [](const ::testing::TestParamInfo<Arm>& info) {
                           return std::string(info.param.robot).substr(0, std::string(info.param.robot).find('.'));
                         });

}  // namespace
