#pragma once
// The two parts of the plant's dynamics stage (dynamics_stage.cpp), for the integrator.
#include <cmath>

#include "internal.hpp"

namespace mrm::detail {

// friction_torque() without the terms whose coefficients are zero (the same value: a zero
// coefficient times a finite exp or tanh adds an exact zero).
inline double friction_of(const Friction& f, unsigned char kind, double dq) noexcept {
  switch (kind) {
    case 0:
      return f.viscous * dq;
    case 1:
      return f.viscous * dq + f.coulomb * std::tanh(dq / f.smoothing_velocity);
    default:
      return friction_torque(f, dq);
  }
}

// The link-side joint force gamma (tau - d - f + I_m gamma phi), N m, of one joint (Eq. 1's right-hand side).
inline double joint_force_of(double tau, double d, double fr, double phi, double g, double Im) noexcept {
  const double motor_side = tau - d - fr + Im * g * phi;
  return g * motor_side;
}

// The part that depends on (q, dq) only: kinematics, friction, and the factorization (the
// articulated inertias of either ABA variant); reused when (q, dq) is bitwise that of the last call.
// remember = false: (q, dq) is known to be new; neither check nor record it for reuse.
PlantStatus dynamics_state(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                           bool remember = true) noexcept;

// The solve: link side M q'' + b = tau_s and motor side Eq. (1) together, with the actuation
// (tau, d, phi) now in pd. Needs dynamics_state() at the same (q, dq).
PlantStatus dynamics_solve(const PlantModel& pm, PlantData& pd) noexcept;

// Whether an RK4 stage after the first must actuate again: saturation alone (no faults, no
// expressions) depends on u only, already done at the first stage.
inline bool later_stage_actuates(const PlantModel& pm, PlantData& pd) noexcept {
  return !pm.faults.empty() || !internal(pd).disturbance_expr.empty();
}

// Classical RK4 (plant_step and the batched plant): each stage at t + rk4_stage_c[k] h.
// rk4_accumulate adds stage k's (dq, ddq) to sum_q and sum_dq (k1 + 2 k2 + 2 k3 + k4, in that
// order) and builds the next stage's state in (sq, sdq); rk4_finish writes x = x0 + h/6 sum and
// tells whether it is finite.
inline constexpr double rk4_stage_c[4] = {0.0, 0.5, 0.5, 1.0};
inline void rk4_accumulate(int k, int n, double h, const double* xq, const double* xdq, const double* dq,
                           const double* ddq, double* sum_q, double* sum_dq, double* sq, double* sdq) noexcept {
  constexpr double weight[4] = {1.0, 2.0, 2.0, 1.0};
  const double a = k < 3 ? rk4_stage_c[k + 1] * h : 0.0;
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
inline bool rk4_finish(int n, double h, const double* xq, const double* xdq, const double* sum_q, const double* sum_dq,
                       PlantState& x) noexcept {
  const double h6 = h / 6.0;
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    const double qi = xq[i] + h6 * sum_q[i], dqi = xdq[i] + h6 * sum_dq[i];
    x.q[i] = qi;
    x.dq[i] = dqi;
    finite = finite && std::isfinite(qi) && std::isfinite(dqi);
  }
  return finite;
}

}  // namespace mrm::detail
