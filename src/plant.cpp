#include "mrm/plant.hpp"

#include <muParser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include "realtime_violation.hpp"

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

// The variable slots that `text` reads, from muParser's own parse of it (so that the memo below
// sees every variable the bytecode reads). Disabled when the parse reports anything unexpected.
PlantData::ExpressionMemo make_memo(const std::string& text, const std::vector<VariableBinding>& bindings,
                                    const std::vector<NamedConstant>& constants) {
  PlantData::ExpressionMemo memo;
  try {
    mu::Parser parser;
    define_expression_constants(parser, constants);  // as Expression does
    for (const VariableBinding& b : bindings) parser.DefineVar(b.name, b.address);
    parser.SetExpr(text);
    for (const auto& used : parser.GetUsedVar()) {
      const std::string& name = used.first;  // not a structured binding: clang 14 cannot capture one
      double* const address = used.second;
      const auto it = std::find_if(bindings.begin(), bindings.end(), [&](const VariableBinding& b) { return b.name == name; });
      if (it == bindings.end() || it->address != address) return memo;  // not one of ours: no reuse
      memo.inputs.push_back(address);
    }
  } catch (...) {
    return memo;
  }
  memo.last.assign(memo.inputs.size(), 0.0);
  memo.enabled = true;
  return memo;
}

// e.eval(), or its last value when the inputs it reads are bitwise unchanged (a compiled
// muParser expression is a pure function of its variables).
double eval_memo(const Expression& e, PlantData::ExpressionMemo& memo) noexcept {
  if (!memo.enabled) return e.eval();
  const std::size_t m = memo.inputs.size();
  if (memo.valid) {
    bool same = true;
    for (std::size_t k = 0; k < m && same; ++k) same = std::memcmp(memo.inputs[k], &memo.last[k], sizeof(double)) == 0;
    if (same) return memo.value;
  }
  for (std::size_t k = 0; k < m; ++k) memo.last[k] = *memo.inputs[k];
  memo.value = e.eval();
  memo.valid = true;
  return memo.value;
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
  if (pm.faults.empty()) {
    // Without faults phi and failed stay zero, and tau is tau_sat (already within the limits).
    for (int i = 0; i < n; ++i) {
      const double v = std::clamp(u[i], pd.limit_min[i], pd.limit_max[i]);
      pd.tau_sat[i] = v;
      pd.tau[i] = v;
      pd.expr_tau[i] = v;
    }
    return;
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
        const auto e = static_cast<std::size_t>(pd.fault_expr_index[k]);
        const double value = eval_memo(pd.fault_expr[e], pd.fault_memo[e]);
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
  if (pd.disturbance_expr.empty()) return;  // d stays zero
  for (int i = 0; i < pm.model.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double value = eval_memo(pd.disturbance_expr[k], pd.disturbance_memo[k]);
    pd.d[i] = pm.disturbance.side == DisturbanceSide::joint
                  ? value / pm.model.modules[static_cast<std::size_t>(i)].gear_ratio
                  : value;
  }
}

// friction_torque() without the terms whose coefficients are zero (the same value: a zero
// coefficient times a finite exp or tanh adds an exact zero).
inline double friction_of(const Friction& f, unsigned char kind, double dq) noexcept {
  switch (kind) {
    case 0: return f.viscous * dq;
    case 1: return f.viscous * dq + f.coulomb * std::tanh(dq / f.smoothing_velocity);
    default: return friction_torque(f, dq);
  }
}

// Stage "dynamics", the part that depends on (q, dq) only: kinematics, friction, and the
// factorization (the articulated inertias of either ABA variant).
// remember = false: (q, dq) is known to be new; neither check nor record it for reuse.
PlantStatus dynamics_state(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                           bool remember = true) noexcept {
  const Model& model = pm.model;
  if (remember && pd.state_valid && q == pd.state_q && dq == pd.state_dq) return PlantStatus::ok;
  pd.state_valid = false;
  const int n = model.dof();
  const double* dqp = dq.data();
  double* fr = pd.friction.data();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    fr[i] = friction_of(model.modules[k].friction, pd.friction_kind[k], dqp[i]);
  }
  const bool ok = model.rotor_coupling ? aba_factor_coupled(model, pd.dyn, q, dq, pd.armature, pd.kappa)
                                       : aba_factor(model, pd.dyn, q, dq, pd.armature);
  if (!ok) return PlantStatus::singular;
  if (remember) {
    pd.state_q = q;
    pd.state_dq = dq;
    pd.state_valid = true;
  }
  return PlantStatus::ok;
}

// Stage "dynamics", the solve: link side M q'' + b = tau_s and motor side Eq. (1) together,
// with the actuation (tau, d, phi) now in pd. Needs dynamics_state() at the same (q, dq).
PlantStatus dynamics_solve(const PlantModel& pm, PlantData& pd) noexcept {
  const Model& model = pm.model;
  const int n = model.dof();
  const double *tau = pd.tau.data(), *d = pd.d.data(), *fr = pd.friction.data(), *phi = pd.phi.data();
  const double *gear = pd.gear.data(), *rotor = pd.rotor.data();
  double* Q = pd.joint_force.data();
  for (int i = 0; i < n; ++i) {
    const double g = gear[i], Im = rotor[i];
    const double motor_side = tau[i] - d[i] - fr[i] + Im * g * phi[i];
    Q[i] = g * motor_side;
  }
  // tau_s = M q'' + b: the link side of each joint's equation (Q minus the rotor terms).
  if (model.rotor_coupling)
    aba_solve_coupled(model, pd.dyn, pd.joint_force, pd.armature, pd.kappa, pd.ddq, pd.tau_s);
  else
    aba_solve(model, pd.dyn, pd.joint_force, pd.armature, pd.ddq, pd.tau_s);
  const double* a = pd.ddq.data();
  bool finite = true;
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(a[i]);
  return finite ? PlantStatus::ok : PlantStatus::non_finite;
}

}  // namespace

PlantData::PlantData(const PlantModel& pm) : dyn(pm.model) {
  const int n = pm.model.dof();
  for (Eigen::VectorXd* v : {&limit_min, &limit_max, &tau_sat, &tau, &phi, &d, &friction, &ddq, &tau_s,
                             &joint_force, &gear, &rotor, &armature, &kappa, &state_q, &state_dq, &actuation_q, &actuation_dq, &actuation_u, &zero,
                             &expr_theta, &expr_dtheta, &expr_tau})
    *v = Eigen::VectorXd::Zero(n);
  failed.assign(static_cast<std::size_t>(n), 0);
  friction_kind.assign(static_cast<std::size_t>(n), 2);
  for (int i = 0; i < n; ++i) {
    const JointModule& m = pm.model.modules[static_cast<std::size_t>(i)];
    gear[i] = m.gear_ratio;
    rotor[i] = m.rotor_inertia;
    armature[i] = m.rotor_inertia * m.gear_ratio * m.gear_ratio;
    kappa[i] = pm.model.rotor_coupling ? m.gear_ratio * m.rotor_inertia : 0.0;
    friction_kind[static_cast<std::size_t>(i)] =
        m.friction.stribeck != 0.0 ? 2 : m.friction.coulomb != 0.0 ? 1 : 0;
  }
  rk4_sum_q = Eigen::VectorXd::Zero(n);
  rk4_sum_dq = Eigen::VectorXd::Zero(n);
  stage.q = Eigen::VectorXd::Zero(n);
  stage.dq = Eigen::VectorXd::Zero(n);
  if (pm.disturbance.given) {
    for (int i = 0; i < n; ++i) {
      SourceLocation where = pm.disturbance.where;
      where.key = "disturbance.torque[" + std::to_string(i) + "]";
      const std::string& text = pm.disturbance.torque[static_cast<std::size_t>(i)];
      const std::vector<VariableBinding> bindings = joint_bindings(*this, i, n);
      disturbance_expr.emplace_back(text, bindings, where, pm.parameters);
      disturbance_memo.push_back(make_memo(text, bindings, pm.parameters));
    }
  }
  for (const FaultSpec& f : pm.faults) {
    if (f.type == FaultType::additive) {
      fault_expr_index.push_back(static_cast<int>(fault_expr.size()));
      const std::vector<VariableBinding> bindings = joint_bindings(*this, f.joint, n);
      fault_expr.emplace_back(f.expr, bindings, f.where, pm.parameters);
      fault_memo.push_back(make_memo(f.expr, bindings, pm.parameters));
    } else {
      fault_expr_index.push_back(-1);
    }
  }
  // Whether any expression may read theta or dtheta (a memo that could not list its inputs
  // counts as reading everything).
  auto reads_state = [&](const ExpressionMemo& memo) {
    if (!memo.enabled) return true;
    for (const double* p : memo.inputs)
      for (int j = 0; j < n; ++j)
        if (p == &expr_theta[j] || p == &expr_dtheta[j]) return true;
    return false;
  };
  expressions_read_state = std::any_of(disturbance_memo.begin(), disturbance_memo.end(), reads_state) ||
                           std::any_of(fault_memo.begin(), fault_memo.end(), reads_state);
}

void plant_actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  const bool has_expr = !pd.disturbance_expr.empty() || !pd.fault_expr.empty();
  if (!has_expr && pm.faults.empty()) {  // saturation only: cheaper than any reuse check
    actuate(pm, pd, t, u);
    return;
  }
  // The outputs depend on u, t, and on (q, dq) only through expressions that read them.
  // Bitwise comparisons: equal bits give equal outputs (+0 and -0 are not taken as the same).
  const auto bytes = static_cast<std::size_t>(pm.model.dof()) * sizeof(double);
  const bool reads_state = pd.expressions_read_state;
  if (pd.actuation_valid && t == pd.actuation_t && std::memcmp(u.data(), pd.actuation_u.data(), bytes) == 0 &&
      (!reads_state || (std::memcmp(q.data(), pd.actuation_q.data(), bytes) == 0 &&
                        std::memcmp(dq.data(), pd.actuation_dq.data(), bytes) == 0)))
    return;  // the same inputs: pd already holds the outputs
  pd.actuation_valid = false;
  if (has_expr) {
    pd.expr_t = t;
    std::memcpy(pd.expr_theta.data(), q.data(), bytes);
    std::memcpy(pd.expr_dtheta.data(), dq.data(), bytes);
  }
  actuate(pm, pd, t, u);
  disturb(pm, pd);
  std::memcpy(pd.actuation_u.data(), u.data(), bytes);
  pd.actuation_t = t;
  if (reads_state) {
    std::memcpy(pd.actuation_q.data(), q.data(), bytes);
    std::memcpy(pd.actuation_dq.data(), dq.data(), bytes);
  }
  pd.actuation_valid = true;
}

PlantStatus plant_forward(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  plant_actuate(pm, pd, t, q, dq, u);
  const PlantStatus st = dynamics_state(pm, pd, q, dq);
  if (st != PlantStatus::ok) return st;
  return dynamics_solve(pm, pd);
}

namespace {
// An RK4 stage after the first: (q, dq) is new, u the same as at the first stage.
PlantStatus later_stage(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  // Saturation alone (no faults, no expressions) depends on u only: already done.
  if (!pm.faults.empty() || !pd.disturbance_expr.empty()) plant_actuate(pm, pd, t, q, dq, u);
  const PlantStatus st = dynamics_state(pm, pd, q, dq, false);
  if (st != PlantStatus::ok) return st;
  return dynamics_solve(pm, pd);
}
}  // namespace

PlantStatus plant_step(const PlantModel& pm, PlantData& pd, PlantState& x, double t, double h,
                       const Eigen::VectorXd& u, Integrator integrator) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (integrator == Integrator::semi_implicit_euler) {
    const PlantStatus st = plant_forward(pm, pd, t, x.q, x.dq, u);
    if (st != PlantStatus::ok) return st;
    x.dq.noalias() += h * pd.ddq;
    x.q.noalias() += h * x.dq;
    return PlantStatus::ok;
  }
  // Classical RK4 on (q, dq); each stage at its own time, so a fault starting inside the step
  // acts from the first stage whose time is at or after its start. rk4_sum_q and rk4_sum_dq
  // collect k1 + 2 k2 + 2 k3 + k4 (in that order); the stage state is built in pd.stage.
  static constexpr double stage_c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double weight[4] = {1.0, 2.0, 2.0, 1.0};
  const int n = static_cast<int>(x.q.size());
  double* sum_q = pd.rk4_sum_q.data();
  double* sum_dq = pd.rk4_sum_dq.data();
  double* sq = pd.stage.q.data();
  double* sdq = pd.stage.dq.data();
  const double* xq = x.q.data();
  const double* xdq = x.dq.data();
  const double* ddq = pd.ddq.data();
  for (int k = 0; k < 4; ++k) {
    const PlantStatus st = k == 0 ? plant_forward(pm, pd, t, x.q, x.dq, u)
                                  : later_stage(pm, pd, t + stage_c[k] * h, pd.stage.q, pd.stage.dq, u);
    if (st != PlantStatus::ok) return st;
    const double* dq = k == 0 ? xdq : sdq;
    const double a = k < 3 ? stage_c[k + 1] * h : 0.0;
    for (int i = 0; i < n; ++i) {
      const double vi = dq[i], ai = ddq[i];
      if (k == 0) {
        sum_q[i] = vi;
        sum_dq[i] = ai;
      } else {
        sum_q[i] += weight[k] * vi;
        sum_dq[i] += weight[k] * ai;
      }
      if (k < 3) {  // the next stage's state
        sq[i] = xq[i] + a * vi;
        sdq[i] = xdq[i] + a * ai;
      }
    }
  }
  const double h6 = h / 6.0;
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    const double qi = xq[i] + h6 * sum_q[i], dqi = xdq[i] + h6 * sum_dq[i];
    x.q[i] = qi;
    x.dq[i] = dqi;
    finite = finite && std::isfinite(qi) && std::isfinite(dqi);
  }
  return finite ? PlantStatus::ok : PlantStatus::non_finite;
}

void plant_system_matrix(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, Eigen::MatrixXd& A) noexcept {
  const Model& model = pm.model;
  const int n = model.dof();
  pd.state_valid = false;  // overwrites the kinematics of the last evaluation
  forward_kinematics(model, pd.dyn, q);
  crba(model, pd.dyn);
  A = pd.dyn.M;
  for (int i = 0; i < n; ++i) {
    A(i, i) += pd.armature[i];
    if (!model.rotor_coupling) continue;
    for (int j = 0; j < i; ++j)
      A(i, j) += pd.gear[i] * pd.rotor[i] * pd.dyn.z[static_cast<std::size_t>(i)].dot(pd.dyn.z[static_cast<std::size_t>(j)]);
  }
}

double plant_energy(const PlantModel& pm, PlantData& pd, const PlantState& x) noexcept {
  const Model& model = pm.model;
  pd.state_valid = false;  // overwrites the kinematics and M of the last evaluation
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
