#pragma once
// Rigid-body dynamics of the link side of a serial chain of revolute joints, on Eigen, for any
// number of joints: forward kinematics, the recursive Newton-Euler algorithm (RNEA) and the
// composite-rigid-body algorithm (CRBA). All quantities in the world (base) frame.
// Functions take (const Model&, DynamicsData&, ...) and allocate nothing.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of the world-frame vectors below
#include <vector>

#include "mrm/model.hpp"

namespace mrm {

struct DynamicsData {
  explicit DynamicsData(const Model& model);
  int n = 0;
  // Written by forward_kinematics():
  std::vector<Eigen::Matrix3d> R;        // n, world orientation of joint frame i
  std::vector<Eigen::Vector3d> p;        // n, world position of joint i's origin, m
  std::vector<Eigen::Vector3d> z;        // n, world joint axis (unit)
  std::vector<Eigen::Vector3d> c;        // n, world centre of mass of link i, m
  std::vector<Eigen::Matrix3d> I;        // n, world inertia of link i about its COM, kg m^2
  // Written by rnea():
  std::vector<Eigen::Vector3d> omega;    // n, angular velocity of link i, rad/s
  std::vector<Eigen::Vector3d> domega;   // n, angular acceleration, rad/s^2
  std::vector<Eigen::Vector3d> acc;      // n, linear acceleration of joint i's origin, m/s^2
  std::vector<Eigen::Vector3d> force;    // n, force on link i from link i-1, N
  std::vector<Eigen::Vector3d> moment;   // n, moment about p_i on link i from link i-1, N m
  // Written by crba(): composite body i..n-1
  std::vector<double> cm;                // n, mass, kg
  std::vector<Eigen::Vector3d> cc;       // n, centre of mass, m
  std::vector<Eigen::Matrix3d> cI;       // n, inertia about cc, kg m^2
  Eigen::MatrixXd M;                     // n x n joint-space inertia (link side only)
};

// Link frames, axes, COMs and world inertias at q.
void forward_kinematics(const Model& model, DynamicsData& data, const Eigen::VectorXd& q) noexcept;

// Inverse dynamics (link side): tau = M(q) ddq + C(q,dq) dq + g_scale * G(q), N m at the joints.
// Uses the kinematics already in data (call forward_kinematics first).
void rnea(const Model& model, DynamicsData& data, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
          double gravity_scale, Eigen::Ref<Eigen::VectorXd> tau) noexcept;

// Joint-space inertia matrix into data.M (uses the kinematics already in data).
void crba(const Model& model, DynamicsData& data) noexcept;

}  // namespace mrm
