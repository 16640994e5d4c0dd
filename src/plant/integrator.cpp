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
  if (detail::later_stage_actuates(pm, pd)) plant_actuate(pm, pd, t, q, dq, u);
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
                                  : later_stage(pm, pd, t + detail::rk4_stage_c[k] * h, in.stage.q, in.stage.dq, u);
    if (st != PlantStatus::ok) return st;
    detail::rk4_accumulate(k, n, h, xq, xdq, k == 0 ? xdq : sdq, ddq, sum_q, sum_dq, sq, sdq);
  }
  return detail::rk4_finish(n, h, xq, xdq, sum_q, sum_dq, x) ? PlantStatus::ok : PlantStatus::non_finite;
}

}  // namespace mrm
