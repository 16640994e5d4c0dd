// The articulated-body algorithm (Featherstone) for the chain with each joint's reflected rotor
// inertia added to its D_i: O(n) forward dynamics in two variants (docs/model.md):
// aba_factor/aba_solve for rotor_coupling false, and aba_factor_coupled/aba_solve_coupled for
// rotor_coupling true (Eq. 1's rotor terms; the second half of this file). Both share the
// kinematics pass, the force pass and the helpers below.
#include <cmath>

#include "aba_kernels.hpp"
#include "mrm/multibody/dynamics.hpp"

namespace mrm {

using namespace dynamics_kernels;

namespace {

// Stores 1 / D, D = S^T I^A S + armature, the pivot of link L's joint; false when D is not a
// positive finite number (the articulated inertia is then not usable).
inline bool store_inverse_pivot(ArticulatedLink& L, double D) noexcept {
  if (!(D > 0.0) || !std::isfinite(D)) return false;
  L.inv_D = 1.0 / D;
  return true;
}

// The scalar chain for the kernels of aba_kernels.hpp: DynamicsData's fields and the model's.
struct ScalarChain {
  using T = double;
  const Model& model;
  DynamicsData& d;
  const Eigen::VectorXd& q_;
  const Eigen::VectorXd& dq_;
  const Eigen::VectorXd& arm;
  const Eigen::VectorXd* Qp = nullptr;
  Eigen::VectorXd* ddq = nullptr;
  Eigen::VectorXd* tau_link = nullptr;
  const Eigen::VectorXd* kappa_ = nullptr;
  int n() const noexcept { return d.n; }
  int kind(int i) const noexcept { return d.axis_kind[static_cast<std::size_t>(i)]; }
  bool inertia_diagonal(int i) const noexcept { return d.inertia_about_origin_diagonal[static_cast<std::size_t>(i)]; }
  const double* origin(int i) const noexcept { return model.modules[static_cast<std::size_t>(i)].origin.data(); }
  const double* axis(int i) const noexcept { return model.modules[static_cast<std::size_t>(i)].axis.data(); }
  const double* com(int i) const noexcept { return model.modules[static_cast<std::size_t>(i)].com.data(); }
  double mass(int i) const noexcept { return model.modules[static_cast<std::size_t>(i)].mass; }
  double armature(int i) const noexcept { return arm[i]; }
  double kappa(int i) const noexcept { return (*kappa_)[i]; }
  double J(int i, int r, int c) const noexcept { return d.inertia_about_origin[static_cast<std::size_t>(i)](r, c); }
  M3 Jm(int i) const noexcept { return ldm(d.inertia_about_origin[static_cast<std::size_t>(i)]); }
  V3 base_inertia_axis() const noexcept { return load3(d.base_inertia_axis); }
  V3 gravity() const noexcept { return load3(model.gravity); }
  double dq(int i) const noexcept { return dq_[i]; }
  void sin_cos(int i, double& s, double& c) const noexcept {
    dynamics_kernels::sin_cos(q_[i], d.angle_cell[static_cast<std::size_t>(i)], s, c);
  }
  double* p(int i) const noexcept { return d.p[static_cast<std::size_t>(i)].data(); }
  double* z(int i) const noexcept { return d.z[static_cast<std::size_t>(i)].data(); }
  ArticulatedLink& link(int i) const noexcept { return d.art[static_cast<std::size_t>(i)]; }
  static bool pivot(ArticulatedLink& L, double D, int) noexcept { return store_inverse_pivot(L, D); }
  double Q(int i) const noexcept { return (*Qp)[i]; }
  void set_out(int i, double qdd, double tl) const noexcept {
    (*ddq)[i] = qdd;
    (*tau_link)[i] = tl;
  }
};

}  // namespace

bool aba_factor(const Model& model, DynamicsData& d, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                const Eigen::VectorXd& armature) noexcept {
  ScalarChain c{model, d, q, dq, armature};
  return aba_factor_kernel(c);
}

void aba_solve(const Model& model, DynamicsData& d, const Eigen::VectorXd& Q, const Eigen::VectorXd& armature,
               Eigen::VectorXd& ddq, Eigen::VectorXd& tau_link) noexcept {
  // q and dq are not read by the solve.
  ScalarChain c{model, d, Q, Q, armature, &Q, &ddq, &tau_link};
  aba_solve_kernel(c);
}

// The coupled variant (rotor_coupling true, docs/model.md "Coupled articulated-body
// algorithm"). Joint i's equation gains kappa_i z_i . (angular acceleration of link i-1), with
// kappa_i = gamma_i I_m,i; since z_i . (omega_{i-1} x z_i dq_i) = 0 this is kappa_i S_i^T a, a the
// parent's acceleration moved to p_i plus link i's velocity product, as ABA's q'' formula
// already reads it. So q''_i = (u_i - V_i^T a) / D_i with V_i = I^A_i^T S_i + kappa_i S_i and
// the articulated inertia handed to the parent is I^A - U V^T / D, U = I^A S: no longer
// symmetric, so all four 3x3 blocks [A B; E C] are general here.
bool aba_factor_coupled(const Model& model, DynamicsData& d, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                        const Eigen::VectorXd& armature, const Eigen::VectorXd& kappa) noexcept {
  ScalarChain c{model, d, q, dq, armature, nullptr, nullptr, nullptr, &kappa};
  return aba_factor_coupled_kernel(c);
}

void aba_solve_coupled(const Model& model, DynamicsData& d, const Eigen::VectorXd& Q, const Eigen::VectorXd& armature,
                       const Eigen::VectorXd& kappa, Eigen::VectorXd& ddq, Eigen::VectorXd& tau_link) noexcept {
  ScalarChain c{model, d, Q, Q, armature, &Q, &ddq, &tau_link, &kappa};
  aba_solve_coupled_kernel(c);
}

}  // namespace mrm
