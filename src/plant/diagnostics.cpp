// Diagnostics of the plant, outside the simulation path: the dense system matrix and the energy.
#include "internal.hpp"

namespace mrm {

void plant_system_matrix(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, Eigen::MatrixXd& A) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  const Model& model = pm.model;
  const int n = model.dof();
  in.state_valid = false;  // overwrites the kinematics of the last evaluation
  forward_kinematics(model, pd.dyn, q);
  crba(model, pd.dyn);
  A = pd.dyn.M;
  for (int i = 0; i < n; ++i) {
    A(i, i) += in.armature[i];
    if (!model.rotor_coupling) continue;
    for (int j = 0; j < i; ++j)
      A(i, j) +=
          in.gear[i] * in.rotor[i] * pd.dyn.z[static_cast<std::size_t>(i)].dot(pd.dyn.z[static_cast<std::size_t>(j)]);
  }
}

double plant_energy(const PlantModel& pm, PlantData& pd, const PlantState& x) noexcept {
  const Model& model = pm.model;
  detail::internal(pd).state_valid = false;  // overwrites the kinematics and M of the last evaluation
  forward_kinematics(model, pd.dyn, x.q);
  crba(model, pd.dyn);
  double energy = 0.5 * x.dq.dot(pd.dyn.M * x.dq);
  for (int i = 0; i < model.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointModule& m = model.modules[k];
    energy += 0.5 * m.rotor_inertia * m.gear_ratio * m.gear_ratio * x.dq[i] * x.dq[i];
    energy -= m.mass * model.gravity.dot(pd.dyn.c[k]);
  }
  return energy;
}

}  // namespace mrm
