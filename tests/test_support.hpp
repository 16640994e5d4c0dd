#pragma once
// Shared helpers for the physics tests.
#include <Eigen/Core>
#include <random>
#include <string>

#include "mrm/io/robot_file.hpp"
#include "mrm/multibody/model.hpp"

namespace mrm::test_support {

inline Model viscous_fixture() { return load_robot_file(std::string(MRM_FIXTURES_DIR) + "/robots/mrm3_viscous.yaml"); }
inline Model mrm3() { return load_robot_file(std::string(MRM_SOURCE_DIR) + "/models/mrm3.yaml"); }

// A longer chain with skewed axes and off-diagonal inertias, to exercise the general algorithms.
inline Model skewed_chain(int n, bool rotor_coupling) {
  Model m;
  m.name = "skewed";
  m.rotor_coupling = rotor_coupling;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    JointModule j;
    j.name = "j" + std::to_string(i + 1);
    j.axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    j.origin = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.1 + 0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
    j.mass = 1.0 + 0.5 * u(rng);
    j.com = Eigen::Vector3d(0.05 + 0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng));
    Eigen::Matrix3d A = Eigen::Matrix3d::Random() * 0.01;
    j.inertia = A * A.transpose() + 0.002 * Eigen::Matrix3d::Identity();
    j.rotor_inertia = 3.45e-5;
    j.gear_ratio = 101;
    j.rated_torque_min = -0.5;
    j.rated_torque_max = 0.5;
    m.modules.push_back(j);
  }
  return m;
}

inline Eigen::VectorXd random_vector(int n, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace mrm::test_support
