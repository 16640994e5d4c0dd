// Independent-reference checks: OUR dynamics and plant (src/multibody/dynamics.cpp, src/plant/) against
// MuJoCo (libmujoco 2.2.2), on models MuJoCo represents exactly (viscous friction only,
// rotor_coupling: false). See docs/mujoco_reference.md.
//
// What is compared with what:
//  - ours: the robot file -> mrm::Model -> mrm::plant_step / crba / rnea / plant_forward;
//  - MuJoCo: the same Model -> export_mjcf -> mj_loadXML -> mj_step / mj_fullM / mj_inverse /
//    mj_forward. In the GeneralModel cases the MJCF is instead WRITTEN BY HAND below from the
//    robot file's numbers, so that neither the exporter nor the loader's inertia convention is
//    trusted by the check.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "chain_model.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/multibody/dynamics.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/plant/plant.hpp"
#include "mujoco_support.hpp"
#include "trajectory_compare.hpp"

namespace {

using mrm_mujoco::MjDataPtr;
using mrm_mujoco::MjModelPtr;
using mrm_mujoco_test::kDt;

MjModelPtr load_mjcf(const std::string& xml) {
  std::string error;
  MjModelPtr m = mrm_mujoco::load_mjcf(xml, error);
  if (!m) ADD_FAILURE() << error << "\n" << xml;
  return m;
}

mrm::Model fixture_model() { return mrm::load_robot_file(std::string(MRM_FIXTURES_DIR) + "/robots/mrm3_viscous.yaml"); }

using mrm_mujoco_test::compare_trajectory;
using mrm_mujoco_test::TrajectoryDiff;

// Link-side M(q) from OUR crba plus the reflected rotor inertia on the diagonal.
Eigen::MatrixXd our_mass_matrix(const mrm::Model& model, mrm::DynamicsData& dd, const Eigen::VectorXd& q) {
  mrm::forward_kinematics(model, dd, q);
  mrm::crba(model, dd);
  Eigen::MatrixXd M = dd.M;
  for (int i = 0; i < model.dof(); ++i) {
    const auto& mod = model.modules[static_cast<std::size_t>(i)];
    M(i, i) += mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio;
  }
  return M;
}

Eigen::MatrixXd mujoco_mass_matrix(const mjModel* m, mjData* d, const Eigen::VectorXd& q) {
  const int n = m->nv;
  for (int i = 0; i < n; ++i) {
    d->qpos[i] = q[i];
    d->qvel[i] = 0.0;
  }
  mj_forward(m, d);
  std::vector<mjtNum> dense(static_cast<std::size_t>(n * n));
  mj_fullM(m, dense.data(), d->qM);
  Eigen::MatrixXd M(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) M(r, c) = dense[static_cast<std::size_t>(r * n + c)];
  return M;
}

// Max relative difference of the mass matrices at `count` random configurations.
double compare_mass_matrices(const mrm::Model& model, const mjModel* m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  mrm::DynamicsData dd(model);
  MjDataPtr d(mj_makeData(m));
  double worst = 0.0;
  for (int s = 0; s < count; ++s) {
    Eigen::VectorXd q(model.dof());
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
    const Eigen::MatrixXd Mo = our_mass_matrix(model, dd, q);
    const Eigen::MatrixXd Mm = mujoco_mass_matrix(m, d.get(), q);
    const double rel = (Mo - Mm).cwiseAbs().maxCoeff() / Mm.cwiseAbs().maxCoeff();
    if (!(rel <= worst)) worst = std::isnan(rel) ? INFINITY : rel;
    EXPECT_LT(rel, 1e-12) << "mass matrix at q = " << q.transpose() << "\nours:\n"
                          << Mo << "\nMuJoCo:\n"
                          << Mm << "\ndifference:\n"
                          << (Mo - Mm);
  }
  return worst;
}

// Link-side inverse dynamics: OUR rnea(q, dq, ddq) + armature*ddq + damping*dq against
// MuJoCo's qfrc_inverse (= M ddq + bias - passive). Returns the max of |diff| / max(1, |tau|).
double compare_inverse_dynamics(const mrm::Model& model, const mjModel* m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-5.0, 5.0), accel(-20.0, 20.0);
  const int n = model.dof();
  mrm::DynamicsData dd(model);
  MjDataPtr d(mj_makeData(m));
  double worst = 0.0;
  for (int s = 0; s < count; ++s) {
    Eigen::VectorXd q(n), dq(n), ddq(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      dq[i] = speed(rng);
      ddq[i] = accel(rng);
    }
    mrm::forward_kinematics(model, dd, q);
    mrm::rnea(model, dd, dq, ddq, 1.0, tau);
    for (int i = 0; i < n; ++i) {
      const auto& mod = model.modules[static_cast<std::size_t>(i)];
      tau[i] +=
          mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio * ddq[i] + mod.gear_ratio * mod.friction.viscous * dq[i];
    }
    for (int i = 0; i < n; ++i) {
      d->qpos[i] = q[i];
      d->qvel[i] = dq[i];
      d->qacc[i] = ddq[i];
      d->ctrl[i] = 0.0;
    }
    mj_inverse(m, d.get());
    Eigen::VectorXd tm(n);
    for (int i = 0; i < n; ++i) tm[i] = d->qfrc_inverse[i];
    const double rel = (tau - tm).cwiseAbs().maxCoeff() / std::max(1.0, tm.cwiseAbs().maxCoeff());
    if (!(rel <= worst)) worst = std::isnan(rel) ? INFINITY : rel;
    EXPECT_LT(rel, 1e-10) << "inverse dynamics at q = " << q.transpose() << ", dq = " << dq.transpose()
                          << ", ddq = " << ddq.transpose() << "\nours:   " << tau.transpose()
                          << "\nMuJoCo: " << tm.transpose();
  }
  return worst;
}

// Forward dynamics of the whole plant (armature, damping, gear, solve): OUR plant_forward's
// ddq against MuJoCo's qacc with ctrl = u (motor side). Returns the max of |diff| / max(1, |ddq|).
double compare_forward_dynamics(const mrm::Model& model, const mjModel* m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-5.0, 5.0), torque(-0.3, 0.3);
  const int n = model.dof();
  const mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  MjDataPtr d(mj_makeData(m));
  double worst = 0.0;
  for (int s = 0; s < count; ++s) {
    Eigen::VectorXd q(n), dq(n), u(n);
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      dq[i] = speed(rng);
      u[i] = torque(rng);
    }
    EXPECT_EQ(mrm::plant_forward(pm, pd, 0.0, q, dq, u), mrm::PlantStatus::ok);
    for (int i = 0; i < n; ++i) {
      d->qpos[i] = q[i];
      d->qvel[i] = dq[i];
      d->ctrl[i] = u[i];
    }
    mj_forward(m, d.get());
    Eigen::VectorXd am(n);
    for (int i = 0; i < n; ++i) am[i] = d->qacc[i];
    const double rel = (pd.ddq - am).cwiseAbs().maxCoeff() / std::max(1.0, am.cwiseAbs().maxCoeff());
    if (!(rel <= worst)) worst = std::isnan(rel) ? INFINITY : rel;
    EXPECT_LT(rel, 1e-10) << "forward dynamics at q = " << q.transpose() << ", dq = " << dq.transpose()
                          << ", u = " << u.transpose() << "\nours:   " << pd.ddq.transpose()
                          << "\nMuJoCo: " << am.transpose();
  }
  return worst;
}

void report(const char* what, double value) { std::printf("[ MuJoCo   ] %s: %.3e\n", what, value); }

Eigen::VectorXd vec3(double a, double b, double c) { return (Eigen::VectorXd(3) << a, b, c).finished(); }

// ---------------------------------------------------------------------------------------------
// A 4-joint arm with everything the fixture leaves at zero: products of inertia, oblique axes,
// COMs and origins off the axes, tilted gravity, different gears and rotors per joint.
const char* const kGeneralRobotYaml = R"(name: general4
gravity: [0.5, -0.3, -9.7]
rotor_coupling: false
modules:
  - name: a
    joint:    { axis: [0, 0, 1], origin: [0.01, -0.02, 0.05] }
    link:     { mass: 1.5, com: [0.01, 0.02, 0.07], inertia: [0.004, 0.0045, 0.0025, 0.0002, -0.0001, 0.00015] }
    motor:    { rotor_inertia: 3.0e-5, gear_ratio: 100, torque_limits: [-1, 1] }
    friction: { viscous: 3.0e-4 }
  - name: b
    joint:    { axis: [0, 0.6, 0.8], origin: [0.02, 0.01, 0.13] }
    link:     { mass: 1.1, com: [0.14, 0.01, -0.02], inertia: [0.0007, 0.009, 0.0092, -0.0003, 0.0002, -0.0001] }
    motor:    { rotor_inertia: 2.5e-5, gear_ratio: 80, torque_limits: [-1, 1] }
    friction: { viscous: 1.0e-4 }
  - name: c
    joint:    { axis: [0.48, 0.6, 0.64], origin: [0.28, -0.01, 0.02] }
    link:     { mass: 0.7, com: [0.12, -0.01, 0.015], inertia: [0.0004, 0.004, 0.0041, 0.0001, -0.00005, 0.0001] }
    motor:    { rotor_inertia: 2.0e-5, gear_ratio: 120, torque_limits: [-1, 1] }
    friction: { viscous: 2.5e-4 }
  - name: d
    joint:    { axis: [0, 1, 0], origin: [0.2, 0, 0] }
    link:     { mass: 0.4, com: [0.05, 0.005, 0], inertia: [0.0002, 0.0008, 0.0009, 0.00003, 0, 0.00001] }
    motor:    { rotor_inertia: 1.0e-5, gear_ratio: 50, torque_limits: [-1, 1] }
    friction: { viscous: 1.0e-4 }
)";

// The same arm written by hand in MJCF (not by export_mjcf): fullinertia takes the file's
// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] as they are; armature = I_m gamma^2 and damping = gamma *
// viscous computed by hand: 3e-5*100^2 = 0.3, 2.5e-5*80^2 = 0.16, 2e-5*120^2 = 0.288,
// 1e-5*50^2 = 0.025; 100*3e-4 = 0.03, 80*1e-4 = 0.008, 120*2.5e-4 = 0.03, 50*1e-4 = 0.005.
const char* const kGeneralRobotMjcf = R"(<mujoco model="general4_by_hand">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="1e-4" gravity="0.5 -0.3 -9.7" integrator="RK4">
    <flag contact="disable" constraint="disable"/>
  </option>
  <worldbody>
    <body name="a" pos="0.01 -0.02 0.05">
      <inertial pos="0.01 0.02 0.07" mass="1.5" fullinertia="0.004 0.0045 0.0025 0.0002 -0.0001 0.00015"/>
      <joint name="a" type="hinge" axis="0 0 1" armature="0.3" damping="0.03" limited="false"/>
      <body name="b" pos="0.02 0.01 0.13">
        <inertial pos="0.14 0.01 -0.02" mass="1.1" fullinertia="0.0007 0.009 0.0092 -0.0003 0.0002 -0.0001"/>
        <joint name="b" type="hinge" axis="0 0.6 0.8" armature="0.16" damping="0.008" limited="false"/>
        <body name="c" pos="0.28 -0.01 0.02">
          <inertial pos="0.12 -0.01 0.015" mass="0.7" fullinertia="0.0004 0.004 0.0041 0.0001 -0.00005 0.0001"/>
          <joint name="c" type="hinge" axis="0.48 0.6 0.64" armature="0.288" damping="0.03" limited="false"/>
          <body name="d" pos="0.2 0 0">
            <inertial pos="0.05 0.005 0" mass="0.4" fullinertia="0.0002 0.0008 0.0009 0.00003 0 0.00001"/>
            <joint name="d" type="hinge" axis="0 1 0" armature="0.025" damping="0.005" limited="false"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="a" gear="100" ctrllimited="false"/>
    <motor joint="b" gear="80" ctrllimited="false"/>
    <motor joint="c" gear="120" ctrllimited="false"/>
    <motor joint="d" gear="50" ctrllimited="false"/>
  </actuator>
</mujoco>
)";

}  // namespace

TEST(MujocoReference, ExportedModelIsWhatMuJoCoCompiles) {
  const mrm::Model model = fixture_model();
  const std::string xml = mrm::export_mjcf(model, kDt, "RK4");
  const MjModelPtr m = load_mjcf(xml);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->nv, model.dof());
  ASSERT_EQ(m->nu, model.dof());
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_EQ(m->opt.timestep, kDt);
  EXPECT_TRUE(m->opt.disableflags & mjDSBL_CONTACT);
  for (int i = 0; i < model.dof(); ++i) {
    const auto& mod = model.modules[static_cast<std::size_t>(i)];
    EXPECT_EQ(m->jnt_type[i], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_limited[i], 0);
    EXPECT_EQ(m->dof_frictionloss[i], 0.0);
    EXPECT_DOUBLE_EQ(m->dof_armature[i], mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio);
    EXPECT_DOUBLE_EQ(m->dof_damping[i], mod.gear_ratio * mod.friction.viscous);
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * i], mod.gear_ratio);
    EXPECT_EQ(m->actuator_ctrllimited[i], 0);
    EXPECT_EQ(m->body_mass[i + 1], mod.mass);
  }
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m->opt.gravity[k], model.gravity[k]);
}

TEST(MujocoReference, ExportNotesWhatMuJoCoCannotRepresent) {
  mrm::Model model = fixture_model();
  EXPECT_EQ(mrm::export_mjcf(model, kDt, "RK4").find("NOT REPRESENTED"), std::string::npos);
  model.rotor_coupling = true;
  model.modules[1].friction.coulomb = 0.01;
  const std::string xml = mrm::export_mjcf(model, kDt, "Euler");
  EXPECT_NE(xml.find("Coulomb/Stribeck"), std::string::npos);
  EXPECT_NE(xml.find("rotor_coupling is true"), std::string::npos);
  EXPECT_TRUE(load_mjcf(xml));  // still a valid model
  EXPECT_THROW(mrm::export_mjcf(model, kDt, "rk4"), std::invalid_argument);
}

// The fixture scenario (open_loop_viscous.yaml): ours with RK4 against MuJoCo's RK4.
TEST(MujocoReference, FixtureOpenLoopTrajectoryAgrees) {
  const mrm::Model model = fixture_model();
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  const TrajectoryDiff r =
      compare_trajectory(model, m.get(), vec3(0.1, -0.2, 0.3), vec3(0, 0, 0), mrm::Integrator::rk4);
  report("fixture open loop, max |q_ours - q_mujoco| over 5000 RK4 steps (rad)", r.max_q);
  report("fixture open loop, max |dq_ours - dq_mujoco| (rad/s)", r.max_dq);
  EXPECT_TRUE(r.ours_ok);
  EXPECT_EQ(r.mj_warnings, 0);
  EXPECT_LT(r.max_q, 1e-9) << "worst at t = " << r.at_t;
}

// All three joints moving fast (Coriolis/centrifugal terms large), with gravity.
TEST(MujocoReference, FastMotionTrajectoryAgrees) {
  const mrm::Model model = fixture_model();
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  const TrajectoryDiff r =
      compare_trajectory(model, m.get(), vec3(0.7, 1.1, -1.3), vec3(2.0, -3.0, 4.0), mrm::Integrator::rk4);
  report("fast motion (dq0 = [2, -3, 4]), max |q_ours - q_mujoco| (rad)", r.max_q);
  report("fast motion, max |dq_ours - dq_mujoco| (rad/s)", r.max_dq);
  EXPECT_TRUE(r.ours_ok);
  EXPECT_EQ(r.mj_warnings, 0);
  EXPECT_LT(r.max_q, 1e-9) << "worst at t = " << r.at_t;
}

TEST(MujocoReference, MassMatrixAgrees) {
  const mrm::Model model = fixture_model();
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  report("fixture, max relative mass-matrix difference at 5 random q", compare_mass_matrices(model, m.get(), 5, 1u));
}

TEST(MujocoReference, InverseDynamicsAgrees) {
  const mrm::Model model = fixture_model();
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  report("fixture, max relative inverse-dynamics difference at 20 random states",
         compare_inverse_dynamics(model, m.get(), 20, 2u));
}

TEST(MujocoReference, PlantForwardDynamicsAgrees) {
  const mrm::Model model = fixture_model();
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  report("fixture, max relative plant ddq difference at 20 random states",
         compare_forward_dynamics(model, m.get(), 20, 3u));
}

// The link inertia tensor (about the COM, body frame) as MuJoCo compiled it: body_iquat and
// body_inertia are the principal axes and moments.
Eigen::Matrix3d compiled_inertia(const mjModel* m, int body) {
  mjtNum R[9];
  mju_quat2Mat(R, m->body_iquat + 4 * body);
  Eigen::Matrix3d Rm;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Rm(r, c) = R[3 * r + c];
  const Eigen::Vector3d d(m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]);
  return Rm * d.asDiagonal() * Rm.transpose();
}

double max_relative_inertia_difference(const mrm::Model& model, const mjModel* m) {
  double worst = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    const Eigen::Matrix3d& Io = model.modules[static_cast<std::size_t>(i)].inertia;
    worst = std::max(worst, (compiled_inertia(m, i + 1) - Io).cwiseAbs().maxCoeff() / Io.cwiseAbs().maxCoeff());
  }
  return worst;
}

// What MuJoCo compiled from the hand-written file is what our loader read from the YAML:
// [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] and MuJoCo's fullinertia agree (a sign or order mistake in the
// products would show as ~1e-1), frames, axes, armature, damping and gear. MuJoCo 2.2.2
// diagonalizes fullinertia only to ~1e-7 relative, hence the looser inertia tolerance.
TEST(MujocoReference, GeneralModelFileConventionsMatchMuJoCo) {
  const mrm::Model model = mrm::parse_robot_yaml(kGeneralRobotYaml, "general4.yaml");
  const MjModelPtr m = load_mjcf(kGeneralRobotMjcf);
  ASSERT_TRUE(m);
  ASSERT_EQ(m->nv, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const auto& mod = model.modules[static_cast<std::size_t>(i)];
    const int b = i + 1;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m->body_pos[3 * b + k], mod.origin[k], 1e-15) << "module " << i;
      EXPECT_NEAR(m->body_ipos[3 * b + k], mod.com[k], 1e-15) << "module " << i;
      EXPECT_NEAR(m->jnt_axis[3 * i + k], mod.axis[k], 1e-15) << "module " << i;
    }
    EXPECT_EQ(m->body_quat[4 * b], 1.0);
    EXPECT_DOUBLE_EQ(m->body_mass[b], mod.mass);
    EXPECT_DOUBLE_EQ(m->dof_armature[i], mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio);
    EXPECT_DOUBLE_EQ(m->dof_damping[i], mod.gear_ratio * mod.friction.viscous);
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * i], mod.gear_ratio);
  }
  const double rel = max_relative_inertia_difference(model, m.get());
  report("general arm, MuJoCo's compiled fullinertia vs the robot file's tensor, max relative difference", rel);
  EXPECT_LT(rel, 1e-6);  // measured 1.7e-7; a flipped product of inertia here gives >= 2e-2
}

// Our dynamics and plant against the hand-written MJCF. Ours is given MuJoCo's compiled
// inertia tensors (see above: they differ from the file's by MuJoCo's ~1e-7 diagonalization
// error), so that the comparison is of the dynamics alone, at round-off.
TEST(MujocoReference, GeneralModelAgainstHandWrittenMjcf) {
  mrm::Model model = mrm::parse_robot_yaml(kGeneralRobotYaml, "general4.yaml");
  const MjModelPtr by_hand = load_mjcf(kGeneralRobotMjcf);
  ASSERT_TRUE(by_hand);
  for (int i = 0; i < model.dof(); ++i)
    model.modules[static_cast<std::size_t>(i)].inertia = compiled_inertia(by_hand.get(), i + 1);
  report("general arm vs hand-written MJCF, max relative mass-matrix difference",
         compare_mass_matrices(model, by_hand.get(), 5, 4u));
  report("general arm vs hand-written MJCF, max relative inverse-dynamics difference",
         compare_inverse_dynamics(model, by_hand.get(), 20, 5u));
  report("general arm vs hand-written MJCF, max relative plant ddq difference",
         compare_forward_dynamics(model, by_hand.get(), 20, 6u));
  Eigen::VectorXd q0(4), dq0(4);
  q0 << 0.3, -0.8, 1.2, 0.4;
  dq0 << -1.5, 2.0, 3.0, -4.0;
  const TrajectoryDiff r = compare_trajectory(model, by_hand.get(), q0, dq0, mrm::Integrator::rk4);
  report("general arm vs hand-written MJCF, max |q_ours - q_mujoco| (rad)", r.max_q);
  EXPECT_TRUE(r.ours_ok);
  EXPECT_EQ(r.mj_warnings, 0);
  EXPECT_LT(r.max_q, 1e-9) << "worst at t = " << r.at_t;
}

// The exporter on the general arm: principal axes computed by the exporter keep the tensor
// exact, so the file's model itself agrees with MuJoCo at round-off.
TEST(MujocoReference, GeneralModelExportedAgrees) {
  const mrm::Model model = mrm::parse_robot_yaml(kGeneralRobotYaml, "general4.yaml");
  const MjModelPtr m = load_mjcf(mrm::export_mjcf(model, kDt, "RK4"));
  ASSERT_TRUE(m);
  const double rel_inertia = max_relative_inertia_difference(model, m.get());
  report("general arm exported, compiled vs model inertia, max relative difference", rel_inertia);
  EXPECT_LT(rel_inertia, 1e-14);
  report("general arm exported, max relative mass-matrix difference", compare_mass_matrices(model, m.get(), 5, 7u));
  report("general arm exported, max relative inverse-dynamics difference",
         compare_inverse_dynamics(model, m.get(), 20, 8u));
  Eigen::VectorXd q0(4), dq0(4);
  q0 << -0.5, 0.4, -1.0, 2.0;
  dq0 << 3.0, -2.5, 1.0, 4.0;
  const TrajectoryDiff r = compare_trajectory(model, m.get(), q0, dq0, mrm::Integrator::rk4);
  report("general arm exported, max |q_ours - q_mujoco| (rad)", r.max_q);
  EXPECT_TRUE(r.ours_ok);
  EXPECT_EQ(r.mj_warnings, 0);
  EXPECT_LT(r.max_q, 1e-9) << "worst at t = " << r.at_t;
}

// MuJoCo's RK4 integrates damping explicitly like ours (the trajectory tests above agree to
// round-off); its Euler treats damping implicitly ((M + h D) ddq = f). Without damping MuJoCo's
// Euler is the plain semi-implicit (symplectic) Euler; with damping it differs from an explicit
// treatment by O(h^2 D/M) per step. Shown here on the fixture.
TEST(MujocoReference, MuJoCoEulerTreatsDampingImplicitly) {
  mrm::Model model = fixture_model();
  const Eigen::VectorXd q0 = vec3(0.7, 1.1, -1.3), dq0 = vec3(2.0, -3.0, 4.0);
  const MjModelPtr damped = load_mjcf(mrm::export_mjcf(model, kDt, "Euler"));
  ASSERT_TRUE(damped);
  const TrajectoryDiff with_damping =
      compare_trajectory(model, damped.get(), q0, dq0, mrm::Integrator::semi_implicit_euler);
  for (auto& mod : model.modules) mod.friction.viscous = 0.0;
  const MjModelPtr undamped = load_mjcf(mrm::export_mjcf(model, kDt, "Euler"));
  ASSERT_TRUE(undamped);
  const TrajectoryDiff without =
      compare_trajectory(model, undamped.get(), q0, dq0, mrm::Integrator::semi_implicit_euler);
  report("Euler, no damping: max |q_ours(semi-implicit Euler) - q_mujoco(Euler)| (rad)", without.max_q);
  report("Euler, damping gamma*viscous: max |q_ours - q_mujoco| (rad)", with_damping.max_q);
  EXPECT_LT(without.max_q, 1e-9) << "our semi-implicit Euler is not MuJoCo's Euler without damping";
  EXPECT_GT(with_damping.max_q, 100 * without.max_q) << "expected MuJoCo's Euler to treat damping implicitly";
}
