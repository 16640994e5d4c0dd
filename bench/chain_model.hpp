#pragma once
// Models shared by the benchmark programs (bench_*.cpp) and mujoco_compare.cpp.
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "mrm/multibody/model.hpp"

namespace mrm_bench {

// An N-module chain: axes z,y,y,z,y,y,...; a z-module's link extends along z, a y-module's
// along x; each origin is 0.1 m along the previous link; masses decrease geometrically. Each
// link is a slender rod (length 0.1 m, radius 0.03 m) about its COM at mid-length. Viscous
// friction only, rotor_coupling false unless asked: what MuJoCo represents exactly.
inline mrm::Model make_chain(int n, bool rotor_coupling = false) {
  mrm::Model model;
  model.name = "chain" + std::to_string(n);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  model.rotor_coupling = rotor_coupling;
  const double L = 0.1, r = 0.03;
  Eigen::Vector3d prev_dir = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < n; ++i) {
    mrm::JointModule m;
    m.name = "j" + std::to_string(i + 1);
    const bool z_axis = (i % 3 == 0);
    m.axis = z_axis ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d dir = z_axis ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    m.origin = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(L * prev_dir);
    m.mass = 1.6 * std::pow(0.95, i);
    m.com = 0.5 * L * dir;
    const double along = 0.5 * m.mass * r * r, across = m.mass * (3 * r * r + L * L) / 12.0;
    m.inertia = Eigen::Matrix3d::Identity() * across;
    const int k = z_axis ? 2 : 0;
    m.inertia(k, k) = along;
    m.rotor_inertia = 3.45e-5;
    m.gear_ratio = 101;
    m.rated_torque_min = -0.5;
    m.rated_torque_max = 0.5;
    m.friction.viscous = 2.0e-4;
    model.modules.push_back(m);
    prev_dir = dir;
  }
  return model;
}

// The open-loop torques of tests/fixtures/open_loop_viscous.yaml (motor side, N m); further
// joints get a similar pattern.
inline void open_loop_torque(double t, Eigen::VectorXd& u) {
  for (int i = 0; i < u.size(); ++i) {
    switch (i) {
      case 0:
        u[i] = 0.05 * std::sin(3 * t);
        break;
      case 1:
        u[i] = 0.08 * std::sin(2 * t + 1.5708);
        break;
      case 2:
        u[i] = 0.03 * std::sin(5 * t + 0.5);
        break;
      default:
        u[i] = 0.02 * std::sin((1 + i % 4) * t + 0.3 * i);
    }
  }
}

inline Eigen::VectorXd initial_q(int n) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = (i == 0 ? 0.1 : i == 1 ? -0.2 : i == 2 ? 0.3 : 0.1 * std::sin(i));
  return q;
}

}  // namespace mrm_bench
