// One plant evaluation (plant_forward) and the integrators that advance the state with it:
// classical RK4 and semi-implicit Euler (plant_step).
#include <cmath>

#include "../realtime_violation.hpp"
#include "dynamics_stage.hpp"
#include "internal.hpp"

namespace mrm {

PlantStatus plant_forward(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  plant_actuate(pm, pd, t, q, dq, u);
  const PlantStatus st = detail::dynamics_state(pm, pd, q, dq);
  if (st != PlantStatus::ok) return st;
  return detail::dynamics_solve(pm, pd);
}

namespace {
// An RK4 stage after the first: (q, dq) is new, u the same as at the first stage.
PlantStatus later_stage(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept {
  // Saturation alone (no faults, no expressions) depends on u only: already done.
  if (!pm.faults.empty() || !detail::internal(pd).disturbance_expr.empty()) plant_actuate(pm, pd, t, q, dq, u);
  const PlantStatus st = detail::dynamics_state(pm, pd, q, dq, false);
  if (st != PlantStatus::ok) return st;
  return detail::dynamics_solve(pm, pd);
}
}  // namespace

PlantStatus plant_step(const PlantModel& pm, PlantData& pd, PlantState& x, double t, double h, const Eigen::VectorXd& u,
                       Integrator integrator) noexcept {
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
  // collect k1 + 2 k2 + 2 k3 + k4 (in that order); the stage state is built in `stage`.
  static constexpr double stage_c[4] = {0.0, 0.5, 0.5, 1.0};
  static constexpr double weight[4] = {1.0, 2.0, 2.0, 1.0};
  detail::PlantInternal& in = detail::internal(pd);
  const int n = static_cast<int>(x.q.size());
  double* sum_q = in.rk4_sum_q.data();
  double* sum_dq = in.rk4_sum_dq.data();
  double* sq = in.stage.q.data();
  double* sdq = in.stage.dq.data();
  const double* xq = x.q.data();
  const double* xdq = x.dq.data();
  const double* ddq = pd.ddq.data();
  for (int k = 0; k < 4; ++k) {
    const PlantStatus st = k == 0 ? plant_forward(pm, pd, t, x.q, x.dq, u)
                                  : later_stage(pm, pd, t + stage_c[k] * h, in.stage.q, in.stage.dq, u);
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

}  // namespace mrm
