// Construction of a plant's workspace: sizes, per-joint constants, compiled expressions.
#include <algorithm>

#include "expression_memo.hpp"
#include "internal.hpp"

namespace mrm {

const char* to_string(PlantStatus s) noexcept {
  switch (s) {
    case PlantStatus::ok:
      return "ok";
    case PlantStatus::non_finite:
      return "non_finite";
    case PlantStatus::singular:
      return "singular";
    case PlantStatus::engine_warning:
      return "engine_warning";
  }
  return "unknown";
}

namespace {
// Bindings of plant_expression_variables() for joint i to the shared buffers in `in`.
std::vector<VariableBinding> joint_bindings(detail::PlantInternal& in, int i, int n) {
  std::vector<VariableBinding> b{
      {"t", &in.expr_t}, {"theta", &in.expr_theta[i]}, {"dtheta", &in.expr_dtheta[i]}, {"tau", &in.expr_tau[i]}};
  for (int j = 0; j < n; ++j) b.push_back({"theta" + std::to_string(j + 1), &in.expr_theta[j]});
  for (int j = 0; j < n; ++j) b.push_back({"dtheta" + std::to_string(j + 1), &in.expr_dtheta[j]});
  return b;
}
}  // namespace

PlantData::PlantData(const PlantModel& pm) : dyn(pm.model) {
  detail::PlantInternal& in = internal_;
  const int n = pm.model.dof();
  for (Eigen::VectorXd* v : {&limit_min,
                             &limit_max,
                             &tau_sat,
                             &tau,
                             &phi,
                             &d,
                             &friction,
                             &ddq,
                             &tau_s,
                             &joint_force,
                             &in.gear,
                             &in.rotor,
                             &in.armature,
                             &in.kappa,
                             &in.state_q,
                             &in.state_dq,
                             &in.actuation_q,
                             &in.actuation_dq,
                             &in.actuation_u,
                             &in.expr_theta,
                             &in.expr_dtheta,
                             &in.expr_tau,
                             &in.rk4_sum_q,
                             &in.rk4_sum_dq,
                             &in.stage.q,
                             &in.stage.dq})
    *v = Eigen::VectorXd::Zero(n);
  failed.assign(static_cast<std::size_t>(n), 0);
  in.friction_kind.assign(static_cast<std::size_t>(n), 2);
  for (int i = 0; i < n; ++i) {
    const JointModule& m = pm.model.modules[static_cast<std::size_t>(i)];
    in.gear[i] = m.gear_ratio;
    in.rotor[i] = m.rotor_inertia;
    in.armature[i] = m.rotor_inertia * m.gear_ratio * m.gear_ratio;
    in.kappa[i] = pm.model.rotor_coupling ? m.gear_ratio * m.rotor_inertia : 0.0;
    in.friction_kind[static_cast<std::size_t>(i)] = m.friction.stribeck != 0.0 ? 2 : m.friction.coulomb != 0.0 ? 1 : 0;
  }
  if (pm.disturbance.given) {
    for (int i = 0; i < n; ++i) {
      SourceLocation where = pm.disturbance.where;
      where.key = "disturbance.torque[" + std::to_string(i) + "]";
      in.disturbance_expr.emplace_back(pm.disturbance.torque[static_cast<std::size_t>(i)], joint_bindings(in, i, n),
                                       where, pm.parameters);
      in.disturbance_memo.push_back(detail::make_memo(in.disturbance_expr.back()));
    }
  }
  for (const FaultSpec& f : pm.faults) {
    if (const auto* add = std::get_if<AdditiveFault>(&f.kind)) {
      in.fault_expr_index.push_back(static_cast<int>(in.fault_expr.size()));
      in.fault_expr.emplace_back(add->expr, joint_bindings(in, f.joint, n), f.where, pm.parameters);
      in.fault_memo.push_back(detail::make_memo(in.fault_expr.back()));
    } else {
      in.fault_expr_index.push_back(-1);
    }
  }
  in.disturbance_value.assign(in.disturbance_expr.size(), 0.0);
  in.fault_value.assign(in.fault_expr.size(), 0.0);
  in.fault_expr_wanted.assign(in.fault_expr.size(), 0);
  in.stuck_locked.assign(pm.faults.size(), 0);
  in.stuck_value.assign(pm.faults.size(), 0.0);
  in.has_stuck = std::any_of(pm.faults.begin(), pm.faults.end(),
                             [](const FaultSpec& f) { return std::holds_alternative<StuckActuator>(f.kind); });
  // Whether any expression reads theta or dtheta.
  auto reads_state = [&](const detail::ExpressionMemo& memo) {
    for (const double* p : memo.inputs)
      for (int j = 0; j < n; ++j)
        if (p == &in.expr_theta[j] || p == &in.expr_dtheta[j]) return true;
    return false;
  };
  in.expressions_read_state = std::any_of(in.disturbance_memo.begin(), in.disturbance_memo.end(), reads_state) ||
                              std::any_of(in.fault_memo.begin(), in.fault_memo.end(), reads_state);
}

}  // namespace mrm
