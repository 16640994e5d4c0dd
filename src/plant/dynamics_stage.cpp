// The plant's dynamics stage: friction, the articulated-body factorization and solve, and the
// reuse of the (q, dq) part (dynamics_stage.hpp).
#include "dynamics_stage.hpp"

#include <cmath>

namespace mrm::detail {

PlantStatus dynamics_state(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                           bool remember) noexcept {
  PlantInternal& in = internal(pd);
  const Model& model = pm.model;
  if (remember && in.state_valid && q == in.state_q && dq == in.state_dq) return PlantStatus::ok;
  in.state_valid = false;
  const int n = model.dof();
  const double* dqp = dq.data();
  double* fr = pd.friction.data();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    fr[i] = friction_of(model.modules[k].friction, in.friction_kind[k], dqp[i]);
  }
  const bool ok = model.rotor_coupling ? aba_factor_coupled(model, pd.dyn, q, dq, in.armature, in.kappa)
                                       : aba_factor(model, pd.dyn, q, dq, in.armature);
  if (!ok) return PlantStatus::singular;
  if (remember) {
    in.state_q = q;
    in.state_dq = dq;
    in.state_valid = true;
  }
  return PlantStatus::ok;
}

PlantStatus dynamics_solve(const PlantModel& pm, PlantData& pd) noexcept {
  const PlantInternal& in = internal(pd);
  const Model& model = pm.model;
  const int n = model.dof();
  const double *tau = pd.tau.data(), *d = pd.d.data(), *fr = pd.friction.data(), *phi = pd.phi.data();
  const double *gear = in.gear.data(), *rotor = in.rotor.data();
  double* Q = pd.joint_force.data();
  for (int i = 0; i < n; ++i) {
    Q[i] = joint_force_of(tau[i], d[i], fr[i], phi[i], gear[i], rotor[i]);
  }
  // tau_s = M q'' + b: the link side of each joint's equation (Q minus the rotor terms).
  if (model.rotor_coupling)
    aba_solve_coupled(model, pd.dyn, pd.joint_force, in.armature, in.kappa, pd.ddq, pd.tau_s);
  else
    aba_solve(model, pd.dyn, pd.joint_force, in.armature, pd.ddq, pd.tau_s);
  const double* a = pd.ddq.data();
  bool finite = true;
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(a[i]);
  return finite ? PlantStatus::ok : PlantStatus::non_finite;
}

}  // namespace mrm::detail
