// The O(n) articulated-body algorithm for the rotor-coupled model (aba_factor_coupled /
// aba_solve_coupled) against a dense solve of Eq. 1 built term by term from CRBA, RNEA and the
// double sums of the paper: chains of 1, 2, 3, 4, 7 and 14 modules (every special case of the
// recursion: link 0, link 1, the tip, and generic links), coordinate and skewed axes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "mrm/multibody/dynamics.hpp"
#include "test_support.hpp"

using namespace mrm;
using mrm::test_support::random_vector;

namespace {

struct Dense {
  Eigen::VectorXd ddq, tau_link;
};

// A q'' = Q - b - kappa .* r with A = M + diag(armature) + (kappa_i z_i . z_j)_{j<i} and
// r_i = sum_{k<j<i} z_i . (z_k x z_j) dq_k dq_j, solved by Eigen's LU.
Dense dense_coupled(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& Q,
                    const Eigen::VectorXd& armature, const Eigen::VectorXd& kappa) {
  const int n = model.dof();
  DynamicsData d(model);
  forward_kinematics(model, d, q);
  crba(model, d);
  Eigen::VectorXd bias(n);
  rnea(model, d, dq, Eigen::VectorXd::Zero(n), 1.0, bias);
  Eigen::MatrixXd A = d.M;
  Eigen::VectorXd rhs = Q - bias;
  for (int i = 0; i < n; ++i) {
    A(i, i) += armature[i];
    for (int j = 0; j < i; ++j) A(i, j) += kappa[i] * d.z[i].dot(d.z[j]);
    double r = 0.0;
    for (int j = 1; j < i; ++j)
      for (int k = 0; k < j; ++k) r += d.z[i].dot(d.z[k].cross(d.z[j])) * dq[k] * dq[j];
    rhs[i] -= kappa[i] * r;
  }
  Dense out;
  out.ddq = A.partialPivLu().solve(rhs);
  out.tau_link = d.M * out.ddq + bias;
  return out;
}

// Like test_support::skewed_chain, with coordinate axes (z, y, y, x, ...) when asked, so that
// the plane-rotation kinematics are covered too, and a large kappa so the coupling is visible.
Model chain(int n, bool skewed) {
  Model m = test_support::skewed_chain(n, true);
  if (!skewed) {
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
    for (int i = 0; i < n; ++i) m.modules[static_cast<std::size_t>(i)].axis = axes[i == 0 ? 0 : 1 + (i % 2)];
  }
  return m;
}

}  // namespace

TEST(CoupledAba, MatchesTheDenseSolveOfEquation1) {
  for (int n : {1, 2, 3, 4, 7, 14}) {
    for (bool skewed : {false, true}) {
      const Model model = chain(n, skewed);
      DynamicsData d(model);
      Eigen::VectorXd armature(n), kappa(n);
      for (int i = 0; i < n; ++i) {
        const JointModule& m = model.modules[static_cast<std::size_t>(i)];
        armature[i] = m.rotor_inertia * m.gear_ratio * m.gear_ratio;
        kappa[i] = 30.0 * m.rotor_inertia * m.gear_ratio;  // 30x the physical coupling: a stronger test
      }
      for (unsigned seed = 1; seed <= 8; ++seed) {
        const Eigen::VectorXd q = random_vector(n, 3.0, seed), dq = random_vector(n, 4.0, seed + 50);
        const Eigen::VectorXd Q = random_vector(n, 20.0, seed + 100);
        ASSERT_TRUE(aba_factor_coupled(model, d, q, dq, armature, kappa));
        Eigen::VectorXd ddq(n), tau_link(n);
        aba_solve_coupled(model, d, Q, armature, kappa, ddq, tau_link);
        const Dense ref = dense_coupled(model, q, dq, Q, armature, kappa);
        const double scale = 1.0 + ref.ddq.cwiseAbs().maxCoeff();
        EXPECT_LT((ddq - ref.ddq).cwiseAbs().maxCoeff(), 1e-11 * scale) << "n " << n << " skewed " << skewed;
        EXPECT_LT((tau_link - ref.tau_link).cwiseAbs().maxCoeff(), 1e-11 * (1.0 + ref.tau_link.cwiseAbs().maxCoeff()))
            << "n " << n << " skewed " << skewed;
      }
    }
  }
}

TEST(CoupledAba, WithoutCouplingItIsTheSymmetricAlgorithm) {
  for (int n : {1, 2, 3, 7}) {
    const Model model = chain(n, true);
    DynamicsData d(model), e(model);
    const Eigen::VectorXd armature = Eigen::VectorXd::Constant(n, 0.35), kappa = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd q = random_vector(n, 3.0, 7), dq = random_vector(n, 4.0, 8), Q = random_vector(n, 20.0, 9);
    ASSERT_TRUE(aba_factor_coupled(model, d, q, dq, armature, kappa));
    ASSERT_TRUE(aba_factor(model, e, q, dq, armature));
    Eigen::VectorXd a1(n), t1(n), a2(n), t2(n);
    aba_solve_coupled(model, d, Q, armature, kappa, a1, t1);
    aba_solve(model, e, Q, armature, a2, t2);
    EXPECT_LT((a1 - a2).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + a2.cwiseAbs().maxCoeff())) << "n " << n;
    EXPECT_LT((t1 - t2).cwiseAbs().maxCoeff(), 1e-13 * (1.0 + t2.cwiseAbs().maxCoeff())) << "n " << n;
  }
}

TEST(CoupledAba, CouplingChangesTheAccelerations) {
  // Guards the test above against a coupling term that never acts.
  const Model model = chain(3, false);
  DynamicsData d(model);
  const Eigen::VectorXd armature = Eigen::VectorXd::Constant(3, 0.35);
  const Eigen::VectorXd q = random_vector(3, 3.0, 1), dq = random_vector(3, 4.0, 2), Q = random_vector(3, 20.0, 3);
  Eigen::VectorXd a0(3), a1(3), t(3);
  ASSERT_TRUE(aba_factor_coupled(model, d, q, dq, armature, Eigen::VectorXd::Zero(3)));
  aba_solve_coupled(model, d, Q, armature, Eigen::VectorXd::Zero(3), a0, t);
  const Eigen::VectorXd kappa = Eigen::VectorXd::Constant(3, 0.1);
  ASSERT_TRUE(aba_factor_coupled(model, d, q, dq, armature, kappa));
  aba_solve_coupled(model, d, Q, armature, kappa, a1, t);
  EXPECT_GT((a1 - a0).cwiseAbs().maxCoeff(), 1e-3 * a0.cwiseAbs().maxCoeff());
}
