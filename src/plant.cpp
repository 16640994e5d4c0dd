#include "mrm/plant.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace mrm {

const char* to_string(PlantStatus s) noexcept {
  switch (s) {
    case PlantStatus::ok: return "ok";
    case PlantStatus::non_finite: return "non_finite";
    case PlantStatus::singular: return "singular";
  }
  return "unknown";
}

namespace {

// Bindings of plant_expression_variables() for joint i to the shared buffers in pd.
std::vector<VariableBinding> joint_bindings(PlantData& pd, int i, int n) {
  std::vector<VariableBinding> b{{"t", &pd.expr_t},
                                 {"theta", &pd.expr_theta[i]},
                                 {"dtheta", &pd.expr_dtheta[i]},
                                 {"tau", &pd.expr_tau[i]}};
  for (int j = 0; j < n; ++j) b.push_back({"theta" + std::to_string(j + 1), &pd.expr_theta[j]});
  for (int j = 0; j < n; ++j) b.push_back({"dtheta" + std::to_string(j + 1), &pd.expr_dtheta[j]});
  return b;
}

bool active(const FaultSpec& f, double t) noexcept { return t >= f.at; }

// Stage "actuate": true limits, saturation, actuator faults, applied torque; and phi (Eq. 2).
void actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& u) noexcept {
  const int n = pm.model.dof();
  for (int i = 0; i < n; ++i) {
    const JointModule& m = pm.model.modules[static_cast<std::size_t>(i)];
    pd.limit_min[i] = m.rated_torque_min;
    pd.limit_max[i] = m.rated_torque_max;
  }
  for (const FaultSpec& f : pm.faults)  // a later torque_limits fault replaces an earlier one
    if (f.type == FaultType::torque_limits && active(f, t)) {
      pd.limit_min[f.joint] = f.limit_min;
      pd.limit_max[f.joint] = f.limit_max;
    }
  for (int i = 0; i < n; ++i) pd.tau_sat[i] = std::clamp(u[i], pd.limit_min[i], pd.limit_max[i]);
  pd.tau = pd.tau_sat;
  pd.expr_tau = pd.tau_sat;
  pd.phi.setZero();
  std::fill(pd.failed.begin(), pd.failed.end(), 0);
  for (std::size_t k = 0; k < pm.faults.size(); ++k) {
    const FaultSpec& f = pm.faults[k];
    if (!active(f, t)) continue;
    const int i = f.joint;
    switch (f.type) {
      case FaultType::loss_of_effectiveness: pd.tau[i] *= 1.0 - f.fraction; break;
      case FaultType::bias: pd.tau[i] += f.torque; break;
      case FaultType::failure: pd.failed[static_cast<std::size_t>(i)] = 1; break;
      case FaultType::torque_limits: break;  // handled above
      case FaultType::additive: {
        const double value = pd.fault_expr[static_cast<std::size_t>(pd.fault_expr_index[k])].eval();
        if (f.domain == FaultDomain::torque)
          pd.tau[i] += value;
        else
          pd.phi[i] += value;
        break;
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    // The actuator cannot exceed its true limits, whatever fault acts inside it.
    pd.tau[i] = pd.failed[static_cast<std::size_t>(i)] ? 0.0 : std::clamp(pd.tau[i], pd.limit_min[i], pd.limit_max[i]);
  }
}

// Stage "disturb": motor-side disturbance torque.
void disturb(const PlantModel& pm, PlantData& pd) noexcept {
  if (pd.disturbance_expr.empty()) {
    pd.d.setZero();
    return;
  }
  for (int i = 0; i < pm.model.dof(); ++i) {
    const double value = pd.disturbance_expr[static_cast<std::size_t>(i)].eval();
    pd.d[i] = pm.disturbance.side == DisturbanceSide::joint
                  ? value / pm.model.modules[static_cast<std::size_t>(i)].gear_ratio
                  : value;
  }
}

// Eq. (1): sum_{j<i} sum_{k<j} z_i^T (z_k x z_j) dq_k dq_j for every i, in O(n): the inner sum is
// the velocity-product part of link (i-1)'s angular acceleration, accumulated joint by joint.
void rotor_velocity_terms(const DynamicsData& dd, const Eigen::VectorXd& dq, Eigen::VectorXd& out) noexcept {
  Eigen::Vector3d omega_prev = Eigen::Vector3d::Zero();  // angular velocity of link i-1
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();         // sum_{j<i} omega_{j-1} x z_j dq_j
  for (int i = 0; i < dd.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    out[i] = dd.z[k].dot(sum);
    sum += omega_prev.cross(dd.z[k]) * dq[i];
    omega_prev += dd.z[k] * dq[i];
  }
}

// Stage "dynamics": link side M q'' + b = tau_s and motor side Eq. (1) solved together.
PlantStatus dynamics(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, const Eigen::VectorXd& dq) noexcept {
  const Model& model = pm.model;
  const int n = model.dof();
  forward_kinematics(model, pd.dyn, q);
  rnea(model, pd.dyn, dq, pd.zero, 1.0, pd.bias);
  crba(model, pd.dyn);
  pd.A = pd.dyn.M;
  if (model.rotor_coupling) rotor_velocity_terms(pd.dyn, dq, pd.rotor_velocity_term);
  for (int i = 0; i < n; ++i) {
    const JointModule& m = model.modules[static_cast<std::size_t>(i)];
    const double g = m.gear_ratio, Im = m.rotor_inertia;
    pd.friction[i] = friction_torque(m.friction, dq[i]);
    pd.A(i, i) += Im * g * g;
    double motor_side = pd.tau[i] - pd.d[i] - pd.friction[i] + Im * g * pd.phi[i];
    if (model.rotor_coupling) {
      for (int j = 0; j < i; ++j) pd.A(i, j) += g * Im * pd.dyn.z[static_cast<std::size_t>(i)].dot(pd.dyn.z[static_cast<std::size_t>(j)]);
      motor_side -= Im * pd.rotor_velocity_term[i];
    }
    pd.rhs[i] = g * motor_side - pd.bias[i];
  }
  if (model.rotor_coupling) {
    pd.lu.compute(pd.A);
    pd.ddq.noalias() = pd.lu.solve(pd.rhs);
  } else {
    pd.llt.compute(pd.A);
    if (pd.llt.info() != Eigen::Success) return PlantStatus::singular;
    pd.ddq.noalias() = pd.llt.solve(pd.rhs);
  }
  pd.tau_s = pd.bias;
  pd.tau_s.noalias() += pd.dyn.M * pd.ddq;
  return pd.ddq.allFinite() ? PlantStatus::ok : PlantStatus::non_finite;
}

}  // namespace

PlantData::PlantData(const PlantModel& pm) : dyn(pm.model) {
  const int n = pm.model.dof();
  for (Eigen::VectorXd* v : {&limit_min, &limit_max, &tau_sat, &tau, &phi, &d, &friction, &bias,
                             &rotor_velocity_term, &rhs, &ddq, &tau_s, &zero, &expr_theta, &expr_dtheta, &expr_tau})
    *v = Eigen::VectorXd::Zero(n);
  failed.assign(static_cast<std::size_t>(n), 0);
  A = Eigen::MatrixXd::Zero(n, n);
  llt = Eigen::LLT<Eigen::MatrixXd>(n);
  lu = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
  for (int k = 0; k < 4; ++k) {
    k_q[k] = Eigen::VectorXd::Zero(n);
    k_dq[k] = Eigen::VectorXd::Zero(n);
  }
  stage.q = Eigen::VectorXd::Zero(n);
  stage.dq = Eigen::VectorXd::Zero(n);
  if (pm.disturbance.given) {
    for (int i = 0; i < n; ++i) {
      SourceLocation where = pm.disturbance.where;
      where.key = "disturbance.torque[" + std::to_string(i) + "]";
      disturbance_expr.emplace_back(pm.disturbance.torque[static_cast<std::size_t>(i)], joint_bindings(*this, i, n), where);
    }
  }
  for (const FaultSpec& f : pm.faults) {
    if (f.type == FaultType::additive) {
      fault_expr_index.push_back(static_cast<int>(fault_expr.size()));
      fault_expr.emplace_back(f.expr, joint_bindings(*this, f.joint, n), f.where);
    } else {
      fault_expr_index.push_back(-1);
    }
  }
}

void plant_actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  pd.expr_t = t;
  pd.expr_theta = q;
  pd.expr_dtheta = dq;
  actuate(pm, pd, t, u);
  disturb(pm, pd);
}

PlantStatus plant_forward(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  plant_actuate(pm, pd, t, q, dq, u);
  return dynamics(pm, pd, q, dq);
}

PlantStatus plant_step(const PlantModel& pm, PlantData& pd, PlantState& x, double t, double h,
                       const Eigen::VectorXd& u, Integrator integrator) noexcept {
  if (integrator == Integrator::semi_implicit_euler) {
    const PlantStatus st = plant_forward(pm, pd, t, x.q, x.dq, u);
    if (st != PlantStatus::ok) return st;
    x.dq.noalias() += h * pd.ddq;
    x.q.noalias() += h * x.dq;
    return PlantStatus::ok;
  }
  // Classical RK4 on (q, dq); each stage at its own time, so a fault starting inside the step
  // acts from the first stage whose time is at or after its start.
  static constexpr double stage_c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int k = 0; k < 4; ++k) {
    if (k == 0) {
      pd.stage.q = x.q;
      pd.stage.dq = x.dq;
    } else {
      const double a = stage_c[k] * h;
      pd.stage.q = x.q + a * pd.k_q[k - 1];
      pd.stage.dq = x.dq + a * pd.k_dq[k - 1];
    }
    const PlantStatus st = plant_forward(pm, pd, t + stage_c[k] * h, pd.stage.q, pd.stage.dq, u);
    if (st != PlantStatus::ok) return st;
    pd.k_q[k] = pd.stage.dq;
    pd.k_dq[k] = pd.ddq;
  }
  x.q += (h / 6.0) * (pd.k_q[0] + 2.0 * pd.k_q[1] + 2.0 * pd.k_q[2] + pd.k_q[3]);
  x.dq += (h / 6.0) * (pd.k_dq[0] + 2.0 * pd.k_dq[1] + 2.0 * pd.k_dq[2] + pd.k_dq[3]);
  return (x.q.allFinite() && x.dq.allFinite()) ? PlantStatus::ok : PlantStatus::non_finite;
}

double plant_energy(const PlantModel& pm, PlantData& pd, const PlantState& x) noexcept {
  const Model& model = pm.model;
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
