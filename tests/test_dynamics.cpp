// The link-side rigid-body algorithms and the coupled plant dynamics, checked against physics
// rather than golden numbers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "mrm/multibody/dynamics.hpp"
#include "mrm/plant/plant.hpp"
#include "test_support.hpp"

using namespace mrm;
using mrm::test_support::random_vector;

namespace {

// M column by column from RNEA with unit accelerations, no velocity, no gravity: an
// independent route to the mass matrix.
Eigen::MatrixXd mass_matrix_by_rnea(const Model& model, const Eigen::VectorXd& q) {
  const int n = model.dof();
  DynamicsData d(model);
  forward_kinematics(model, d, q);
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(n), col(n);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
    rnea(model, d, zero, e, 0.0, col);
    M.col(i) = col;
  }
  return M;
}

}  // namespace

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRnea) {
  for (const Model& model : std::vector<Model>{test_support::mrm3(), test_support::skewed_chain(7, false)}) {
    DynamicsData d(model);
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const Eigen::VectorXd q = random_vector(model.dof(), 3.0, seed);
      forward_kinematics(model, d, q);
      crba(model, d);
      EXPECT_LT((d.M - d.M.transpose()).norm(), 1e-14);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
      EXPECT_LT((d.M - mass_matrix_by_rnea(model, q)).norm(), 1e-12 * d.M.norm());
    }
  }
}

TEST(Dynamics, RneaOfForwardDynamicsGivesBackTheTorque) {
  // RNEA(q, dq, FD(q, dq, tau)) = tau to 1e-10, for both the plain and the coupled plant.
  for (bool coupling : {false, true}) {
    for (const Model& base : std::vector<Model>{test_support::mrm3(), test_support::skewed_chain(7, coupling)}) {
      Model model = base;
      model.rotor_coupling = coupling;
      PlantModel pm{model, {}, {}};
      PlantData pd(pm);
      const int n = model.dof();
      for (unsigned seed = 1; seed <= 10; ++seed) {
        const Eigen::VectorXd q = random_vector(n, 3.0, seed), dq = random_vector(n, 4.0, seed + 100);
        const Eigen::VectorXd u = random_vector(n, 0.4, seed + 200);
        ASSERT_EQ(plant_forward(pm, pd, 0.0, q, dq, u), PlantStatus::ok);
        DynamicsData d(model);
        forward_kinematics(model, d, q);
        Eigen::VectorXd tau(n);
        rnea(model, d, dq, pd.ddq, 1.0, tau);
        // Link side: what the torque sensors measure drives the links.
        EXPECT_LT((tau - pd.tau_s).cwiseAbs().maxCoeff(), 1e-10) << "coupling " << coupling;
        // Motor side, Eq. (1) written out with its double sums (independent of the O(n) recursion).
        for (int i = 0; i < n; ++i) {
          const JointModule& m = model.modules[static_cast<std::size_t>(i)];
          double lhs = m.rotor_inertia * m.gear_ratio * pd.ddq[i] + friction_torque(m.friction, dq[i]) +
                       pd.tau_s[i] / m.gear_ratio;
          if (coupling) {
            const auto& z = d.z;
            for (int j = 0; j < i; ++j) lhs += m.rotor_inertia * z[i].dot(z[j]) * pd.ddq[j];
            for (int j = 1; j < i; ++j)
              for (int k = 0; k < j; ++k) lhs += m.rotor_inertia * z[i].dot(z[k].cross(z[j])) * dq[k] * dq[j];
          }
          EXPECT_NEAR(lhs, pd.tau[i], 1e-10 * (1.0 + std::abs(lhs))) << "joint " << i << " coupling " << coupling;
        }
      }
    }
  }
}

TEST(Dynamics, GravityTorqueMatchesStaticMoments) {
  // At q = 0 with the arm stretched along x, the gravity torque on joint 2 (axis y) is the sum of
  // the links' weights times their horizontal lever arms: an elementary statics check.
  const Model model = test_support::mrm3();
  DynamicsData d(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3), zero = Eigen::VectorXd::Zero(3);
  forward_kinematics(model, d, q);
  Eigen::VectorXd tau(3);
  rnea(model, d, zero, zero, 1.0, tau);
  const double g = 9.81;
  const double expected_j2 = 1.2 * g * 0.15 + 0.8 * g * (0.30 + 0.125);  // moment about +y of -z weights at +x
  // Weight at +x pulls the link towards -z: a positive rotation about +y; holding it needs -m g x.
  EXPECT_NEAR(tau[1], -expected_j2, 1e-12);
  EXPECT_NEAR(tau[2], -0.8 * g * 0.125, 1e-12);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);
}

TEST(Dynamics, EnergyOfConservativeArmIsConservedOverTenSeconds) {
  Model model = test_support::viscous_fixture();
  for (auto& m : model.modules) m.friction = Friction{};
  model.rotor_coupling = false;
  PlantModel pm{model, {}, {}};
  PlantData pd(pm);
  PlantState x{Eigen::Vector3d(0.3, -0.8, 1.2), Eigen::Vector3d(1.0, -2.0, 3.0)};
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(3);
  const double e0 = plant_energy(pm, pd, x);
  double worst = 0.0;
  const double h = 1e-4;
  for (int k = 0; k < 100000; ++k) {
    ASSERT_EQ(plant_step(pm, pd, x, k * h, h, u, Integrator::rk4), PlantStatus::ok);
    if (k % 100 == 0) worst = std::max(worst, std::abs(plant_energy(pm, pd, x) - e0));
  }
  worst = std::max(worst, std::abs(plant_energy(pm, pd, x) - e0));
  RecordProperty("max_energy_drift_J", std::to_string(worst));
  std::printf("energy %.6f J, max drift over 10 s: %.3e J\n", e0, worst);
  EXPECT_LT(worst, 1e-9 * std::max(1.0, std::abs(e0)));
}

TEST(Dynamics, ViscousFrictionDissipatesEnergyAtTheRightRate) {
  // dE/dt = -sum gamma * viscous * dq^2 (joint side) when no torque acts.
  const Model model = test_support::viscous_fixture();
  PlantModel pm{model, {}, {}};
  PlantData pd(pm);
  PlantState x{Eigen::Vector3d(0.3, -0.8, 1.2), Eigen::Vector3d(1.0, -2.0, 3.0)};
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(3);
  const double h = 1e-5;
  double dissipated = 0.0;
  const double e0 = plant_energy(pm, pd, x);
  for (int k = 0; k < 10000; ++k) {
    double p0 = 0;
    for (int i = 0; i < 3; ++i)
      p0 += model.modules[i].gear_ratio * model.modules[i].friction.viscous * x.dq[i] * x.dq[i];
    ASSERT_EQ(plant_step(pm, pd, x, k * h, h, u, Integrator::rk4), PlantStatus::ok);
    double p1 = 0;
    for (int i = 0; i < 3; ++i)
      p1 += model.modules[i].gear_ratio * model.modules[i].friction.viscous * x.dq[i] * x.dq[i];
    dissipated += 0.5 * h * (p0 + p1);  // trapezoid
  }
  const double e1 = plant_energy(pm, pd, x);
  EXPECT_GT(dissipated, 1e-3);
  EXPECT_NEAR(e0 - e1, dissipated, 1e-6 * dissipated);
}
