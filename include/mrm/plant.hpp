#pragma once
// The plant: a modular manipulator (model.hpp) with joint torque feedback (paper Eq. 1-3),
// actuators with unknown true saturation, faults and disturbances.
//
// PlantModel is immutable once built. PlantData is the mutable workspace, sized once from the
// model; it also owns the compiled fault/disturbance expressions (their variable slots are
// written during evaluation). plant_forward() and plant_step() allocate, throw, lock and print
// nothing; numerical trouble comes back as a PlantStatus.
//
// One evaluation at (t, q, dq) with the held MOTOR-side command u runs these stages:
//   actuate : true limits at t -> tau_sat = clamp(u) -> faults (loss of effectiveness, bias,
//             additive torque-domain, failure) -> applied tau (motor side), and phi (Eq. 2)
//   disturb : d (motor side; a joint-side disturbance is divided by gamma)
//   dynamics: friction, then one linear solve of link side (M q'' + b = tau_s) and motor side
//             (Eq. 1 with -d and + I_m gamma phi) together for q'', and tau_s (joint side).
#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <vector>

#include "mrm/dynamics.hpp"
#include "mrm/expression.hpp"
#include "mrm/model.hpp"
#include "mrm/scenario.hpp"

namespace mrm {

enum class PlantStatus { ok = 0, non_finite, singular };
const char* to_string(PlantStatus s) noexcept;

struct PlantModel {
  Model model;
  DisturbanceSpec disturbance;       // expressions as text; compiled into PlantData
  std::vector<FaultSpec> faults;     // in file order; applied in that order
};

struct PlantState {
  Eigen::VectorXd q;    // n, rad
  Eigen::VectorXd dq;   // n, rad/s
};

struct PlantData {
  // Compiles the model's expressions; throws InputError on a bad expression. Sizes everything.
  // Not copyable or movable: compiled expressions hold the addresses of the expr_* buffers.
  explicit PlantData(const PlantModel& pm);
  PlantData(const PlantData&) = delete;
  PlantData& operator=(const PlantData&) = delete;

  DynamicsData dyn;                 // kinematics, M, bias: written by the dynamics stage

  // Written by the actuate stage (motor side, N m unless said):
  Eigen::VectorXd limit_min;        // n, true lower limit at t
  Eigen::VectorXd limit_max;        // n, true upper limit at t
  Eigen::VectorXd tau_sat;          // n, command after saturation at the true limits
  Eigen::VectorXd tau;              // n, applied torque after faults (never beyond the limits)
  Eigen::VectorXd phi;              // n, rad/s^2, acceleration-domain fault (Eq. 2)
  std::vector<unsigned char> failed;  // n, 1 where a `failure` fault is active
  // Written by the disturb stage:
  Eigen::VectorXd d;                // n, motor-side disturbance tau_id of Eq. (2)
  // Written by the dynamics stage:
  Eigen::VectorXd friction;         // n, motor side f_i(dq_i)
  Eigen::VectorXd bias;             // n, joint side C(q,dq)dq + G(q)
  Eigen::VectorXd rotor_velocity_term;  // n, sum_{k<j<i} z_i^T (z_k x z_j) dq_k dq_j (Eq. 1)
  Eigen::MatrixXd A;                // n x n, M + rotor inertia terms (Eq. 1 times gamma)
  Eigen::VectorXd rhs;              // n
  Eigen::VectorXd ddq;              // n, rad/s^2
  Eigen::VectorXd tau_s;            // n, JOINT side: what each torque sensor measures
  Eigen::LLT<Eigen::MatrixXd> llt;          // rotor_coupling false: A symmetric positive definite
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // rotor_coupling true: A not symmetric

  // Integrator workspace.
  Eigen::VectorXd k_q[4], k_dq[4], zero;
  PlantState stage;

  // Variables of the compiled expressions, written once per evaluation (see
  // plant_expression_variables()): time, and per joint theta, dtheta, tau (after saturation).
  double expr_t = 0.0;
  Eigen::VectorXd expr_theta, expr_dtheta, expr_tau;
  std::vector<Expression> disturbance_expr;   // n, or empty when the scenario has none
  std::vector<int> fault_expr_index;          // per fault: index into fault_expr, or -1
  std::vector<Expression> fault_expr;
};

// All stages at (t, q, dq) with held command u (motor side, N m). Fills pd.ddq, pd.tau_s, ...
PlantStatus plant_forward(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept;

// Only the actuate and disturb stages at (t, q, dq) with command u: fills the limits, tau_sat,
// tau, phi and d, without the dynamics (for reporting what the actuators apply at t).
void plant_actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept;

// Advances x from t by h with u held (RK4 or semi-implicit Euler). On return pd holds the
// outputs of the last stage evaluated (not of the new state).
PlantStatus plant_step(const PlantModel& pm, PlantData& pd, PlantState& x, double t, double h,
                       const Eigen::VectorXd& u, Integrator integrator) noexcept;

// Kinetic + potential energy of the link side plus the rotors' reflected kinetic energy
// 0.5 * sum I_m gamma^2 dq^2 (exact for rotor_coupling = false), J. A diagnostic: allocates.
double plant_energy(const PlantModel& pm, PlantData& pd, const PlantState& x) noexcept;

}  // namespace mrm
