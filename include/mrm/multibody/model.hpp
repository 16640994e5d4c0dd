#pragma once
// The immutable description of a modular robot manipulator (MRM): a serial chain of joint
// modules, each a revolute joint, a link, a motor with a harmonic reducer, and a joint torque
// sensor between reducer output and link. Built once (from a robot file or in code), never
// changed while a simulation runs. Mutable, preallocated workspaces live in Data types
// (dynamics.hpp, plant.hpp), as in Pinocchio's Model/Data split.
//
// Frames and conventions (docs/model.md):
//  - every joint frame is parallel to the base frame at q = 0 and sits at `origin` (m) in the
//    previous joint's frame; `axis` is a unit vector in that frame;
//  - `com` (m) and `inertia` (kg m^2, about the centre of mass) are in the joint's own frame;
//  - motor quantities (rotor inertia, torques, friction) are MOTOR SIDE; the joint (link) side
//    sees gear_ratio times a motor-side torque.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace mrm {

// Motor-side friction of one module as a function of the JOINT velocity dq (rad/s):
//   f(dq) = viscous*dq + (coulomb + stribeck*exp(-stribeck_decay*dq^2)) * tanh(dq/smoothing_velocity)
// Result in N m on the motor side.
struct Friction {
  double viscous = 0.0;              // N m s/rad
  double coulomb = 0.0;              // N m
  double stribeck = 0.0;             // N m
  double stribeck_decay = 0.0;       // s^2/rad^2
  double smoothing_velocity = 1e-3;  // rad/s, > 0
};

// Motor-side friction torque (N m) at joint velocity dq (rad/s).
double friction_torque(const Friction& f, double dq) noexcept;

struct JointModule {
  std::string name;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();    // unit vector, previous joint's frame
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();   // m, in the previous joint's frame
  double mass = 0.0;                                  // kg, link
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // m, joint's own frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 about the COM, joint's own frame
  double rotor_inertia = 0.0;                         // I_m, kg m^2 (motor side)
  double gear_ratio = 1.0;                            // gamma, joint angle = motor angle / gamma
  double rated_torque_min = 0.0;                      // N m, motor side (what the datasheet says)
  double rated_torque_max = 0.0;                      // N m, motor side
  Friction friction;
};

struct Model {
  std::string name;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, base frame
  // true: paper Eq. (1) with the rotor's coupling to the preceding joints' motion;
  // false: only the reflected rotor inertia I_m*gamma^2 (what rigid-body simulators call armature).
  bool rotor_coupling = true;
  std::vector<JointModule> modules;

  int dof() const noexcept { return static_cast<int>(modules.size()); }
};

// Checks the physical validity of a model built in code (the file loader reports the same
// problems with file and line). Returns an empty string when valid, else one message.
std::string check_model(const Model& model);

}  // namespace mrm
