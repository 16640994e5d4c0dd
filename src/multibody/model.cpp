#include "mrm/multibody/model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mrm {

double friction_torque(const Friction& f, double dq) noexcept {
  const double breakaway = f.coulomb + f.stribeck * std::exp(-f.stribeck_decay * dq * dq);
  return f.viscous * dq + breakaway * std::tanh(dq / f.smoothing_velocity);
}

std::string check_model(const Model& model) {
  if (model.modules.empty()) return "a model needs at least one module";
  if (!model.gravity.allFinite()) return "gravity must be finite";
  for (std::size_t i = 0; i < model.modules.size(); ++i) {
    const JointModule& m = model.modules[i];
    const std::string where = "module " + std::to_string(i + 1) + " (" + m.name + "): ";
    if (!(std::abs(m.axis.norm() - 1.0) < 1e-9)) return where + "axis must be a unit vector";
    if (!m.origin.allFinite() || !m.com.allFinite()) return where + "origin and com must be finite";
    if (!(m.mass > 0.0) || !std::isfinite(m.mass)) return where + "mass must be > 0";
    if (!m.inertia.allFinite() || (m.inertia - m.inertia.transpose()).norm() > 1e-12)
      return where + "inertia must be a finite symmetric matrix";
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m.inertia, Eigen::EigenvaluesOnly);
    if (!(eig.eigenvalues().minCoeff() > 0.0)) return where + "inertia must be positive definite";
    if (!(m.rotor_inertia > 0.0) || !std::isfinite(m.rotor_inertia)) return where + "rotor_inertia must be > 0";
    if (!(m.gear_ratio > 0.0) || !std::isfinite(m.gear_ratio)) return where + "gear_ratio must be > 0";
    if (!(m.rated_torque_min < m.rated_torque_max)) return where + "torque limits must satisfy min < max";
    const Friction& f = m.friction;
    if (!(f.viscous >= 0 && f.coulomb >= 0 && f.stribeck >= 0 && f.stribeck_decay >= 0))
      return where + "friction coefficients must be >= 0";
    if (!(f.smoothing_velocity > 0.0)) return where + "friction smoothing_velocity must be > 0";
  }
  return {};
}

}  // namespace mrm
