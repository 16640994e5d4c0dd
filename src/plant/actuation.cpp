// The plant's actuate and disturb stages (true limits, saturation, faults, disturbance) and the
// reuse of their outputs at the same (t, q, dq, u): plant_actuate(), in two halves around the
// expressions' evaluation (actuation.hpp) that the batched plant runs lanes wide.
#include <algorithm>
#include <cstring>
#include <variant>

#include "actuation.hpp"
#include "expression_memo.hpp"
#include "internal.hpp"

namespace mrm {

namespace {

bool active(const FaultSpec& f, double t) noexcept { return fault_active(f, t); }

// One callable from several lambdas, for std::visit: what each fault type does.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;  // clang before 17 does not deduce an aggregate's arguments

// Stage "actuate", its first part: true limits, saturation, and the expressions' tau (the
// saturated command). Without faults phi and failed stay zero, and tau is tau_sat.
void saturate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& u) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  const int n = pm.model.dof();
  for (int i = 0; i < n; ++i) {
    const JointModule& m = pm.model.modules[static_cast<std::size_t>(i)];
    pd.limit_min[i] = m.rated_torque_min;
    pd.limit_max[i] = m.rated_torque_max;
  }
  if (pm.faults.empty()) {
    for (int i = 0; i < n; ++i) {
      const double v = std::clamp(u[i], pd.limit_min[i], pd.limit_max[i]);
      pd.tau_sat[i] = v;
      pd.tau[i] = v;
      in.expr_tau[i] = v;
    }
    return;
  }
  for (const FaultSpec& f : pm.faults)  // a later torque_limits fault replaces an earlier one
    if (const auto* lim = std::get_if<TorqueLimitsFault>(&f.kind); lim && active(f, t)) {
      pd.limit_min[f.joint] = lim->limit_min;
      pd.limit_max[f.joint] = lim->limit_max;
    }
  for (int i = 0; i < n; ++i) pd.tau_sat[i] = std::clamp(u[i], pd.limit_min[i], pd.limit_max[i]);
  pd.tau = pd.tau_sat;
  in.expr_tau = pd.tau_sat;
  pd.phi.setZero();
  std::fill(pd.failed.begin(), pd.failed.end(), 0);
  // The fault expressions this stage reads: those of the active additive faults.
  for (std::size_t k = 0; k < pm.faults.size(); ++k)
    if (const int e = in.fault_expr_index[k]; e >= 0)
      in.fault_expr_wanted[static_cast<std::size_t>(e)] = active(pm.faults[k], t) ? 1 : 0;
}

// Stage "actuate", its second part: actuator faults, applied torque; and phi (Eq. 2). The active
// additive faults' expression values are in in.fault_value.
void apply_faults(const PlantModel& pm, PlantData& pd, double t, bool control_instant) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  const int n = pm.model.dof();
  for (std::size_t k = 0; k < pm.faults.size(); ++k) {
    const FaultSpec& f = pm.faults[k];
    if (!active(f, t)) continue;
    const int i = f.joint;
    std::visit(Overloaded{
                   [&](const LossOfEffectiveness& l) { pd.tau[i] *= 1.0 - l.fraction * ramp_in(t, f.at, l.ramp); },
                   [&](const BiasFault& b) { pd.tau[i] += b.torque * ramp_in(t, f.at, b.ramp); },
                   [&](const ActuatorFailure&) { pd.failed[static_cast<std::size_t>(i)] = 1; },
                   [&](const TorqueLimitsFault&) {},  // applied above, before the saturation
                   [&](const StuckActuator&) {
                     if (!in.stuck_locked[k]) {
                       if (!control_instant) return;  // not locked yet: the torque passes
                       in.stuck_locked[k] = 1;
                       in.stuck_value[k] = pd.tau[i];
                     }
                     pd.tau[i] = in.stuck_value[k];
                   },
                   [&](const auto&) {},  // sensor faults: the sense stage's (Sensors)
                   [&](const AdditiveFault& a) {
                     const double value = in.fault_value[static_cast<std::size_t>(in.fault_expr_index[k])];
                     if (a.domain == FaultDomain::torque)
                       pd.tau[i] += value;
                     else
                       pd.phi[i] += value;
                   },
               },
               f.kind);
  }
  for (int i = 0; i < n; ++i) {
    // The actuator cannot exceed its true limits, whatever fault acts inside it.
    pd.tau[i] = pd.failed[static_cast<std::size_t>(i)] ? 0.0 : std::clamp(pd.tau[i], pd.limit_min[i], pd.limit_max[i]);
  }
}

// Stage "disturb": motor-side disturbance torque, from the expression values in
// in.disturbance_value.
void disturb(const PlantModel& pm, PlantData& pd) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  if (in.disturbance_expr.empty()) return;  // d stays zero
  for (int i = 0; i < pm.model.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double value = in.disturbance_value[k];
    pd.d[i] = pm.disturbance.side == DisturbanceSide::joint
                  ? value / pm.model.modules[static_cast<std::size_t>(i)].gear_ratio
                  : value;
  }
}

}  // namespace

void plant_reset_faults(PlantData& pd) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  std::fill(in.stuck_locked.begin(), in.stuck_locked.end(), 0);
  in.actuation_valid = false;  // the outputs kept may hold a lock's value
}

namespace {

// The halves' bodies, inlined into plant_actuate (the scalar path: a call per RK4 stage, where two
// calls more cost about 80 instructions, 1 % of a closed-loop period; callgrind) and into the
// halves the batched plant calls.
[[gnu::always_inline]] inline bool actuate_begin(const PlantModel& pm, PlantData& pd, double t,
                                                 const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                                 const Eigen::VectorXd& u, bool control_instant) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  // A control instant may lock a stuck fault: its outputs are computed afresh, and a lock taken
  // changes what later calls with the same inputs give.
  if (control_instant && in.has_stuck) in.actuation_valid = false;
  const bool has_expr = !in.disturbance_expr.empty() || !in.fault_expr.empty();
  if (!has_expr && pm.faults.empty()) {  // saturation only: cheaper than any reuse check
    saturate(pm, pd, t, u);
    return false;
  }
  // The outputs depend on u, t, and on (q, dq) only through expressions that read them.
  // Bitwise comparisons: equal bits give equal outputs (+0 and -0 are not taken as the same).
  const auto bytes = static_cast<std::size_t>(pm.model.dof()) * sizeof(double);
  const bool reads_state = in.expressions_read_state;
  if (in.actuation_valid && t == in.actuation_t && std::memcmp(u.data(), in.actuation_u.data(), bytes) == 0 &&
      (!reads_state || (std::memcmp(q.data(), in.actuation_q.data(), bytes) == 0 &&
                        std::memcmp(dq.data(), in.actuation_dq.data(), bytes) == 0)))
    return false;  // the same inputs: pd already holds the outputs
  in.actuation_valid = false;
  if (has_expr) {
    in.expr_t = t;
    std::memcpy(in.expr_theta.data(), q.data(), bytes);
    std::memcpy(in.expr_dtheta.data(), dq.data(), bytes);
  }
  saturate(pm, pd, t, u);
  return true;
}

[[gnu::always_inline]] inline void actuate_end(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& dq, const Eigen::VectorXd& u,
                                               bool control_instant) noexcept {
  detail::PlantInternal& in = detail::internal(pd);
  if (!pm.faults.empty()) apply_faults(pm, pd, t, control_instant);
  disturb(pm, pd);
  pd.d_time = t;
  const auto bytes = static_cast<std::size_t>(pm.model.dof()) * sizeof(double);
  std::memcpy(in.actuation_u.data(), u.data(), bytes);
  in.actuation_t = t;
  if (in.expressions_read_state) {
    std::memcpy(in.actuation_q.data(), q.data(), bytes);
    std::memcpy(in.actuation_dq.data(), dq.data(), bytes);
  }
  in.actuation_valid = true;
}

}  // namespace

namespace detail {

bool plant_actuate_begin(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& dq, const Eigen::VectorXd& u, bool control_instant) noexcept {
  return actuate_begin(pm, pd, t, q, dq, u, control_instant);
}

void plant_actuate_end(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& dq, const Eigen::VectorXd& u, bool control_instant) noexcept {
  actuate_end(pm, pd, t, q, dq, u, control_instant);
}

}  // namespace detail

void plant_actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                   const Eigen::VectorXd& u, bool control_instant) noexcept {
  if (!actuate_begin(pm, pd, t, q, dq, u, control_instant)) return;
  // The expressions one at a time, each reused while its inputs are unchanged.
  detail::PlantInternal& in = detail::internal(pd);
  for (std::size_t e = 0; e < in.fault_expr.size(); ++e)
    if (in.fault_expr_wanted[e]) in.fault_value[e] = detail::eval_memo(in.fault_expr[e], in.fault_memo[e]);
  for (std::size_t i = 0; i < in.disturbance_expr.size(); ++i)
    in.disturbance_value[i] = detail::eval_memo(in.disturbance_expr[i], in.disturbance_memo[i]);
  actuate_end(pm, pd, t, q, dq, u, control_instant);
}

}  // namespace mrm
