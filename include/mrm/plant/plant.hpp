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
//   dynamics: friction, then link side (M q'' + b = tau_s) and motor side (Eq. 1 with -d and
//             + I_m gamma phi) solved together for q'', and tau_s (joint side), in O(n) by the
//             articulated-body algorithm with the reflected rotor inertia I_m gamma^2 as
//             armature; with rotor_coupling true, its variant for Eq. 1's rotor terms
//             (aba_factor_coupled in dynamics.hpp). The dense system matrix of the coupled
//             case is plant_system_matrix(), a diagnostic.
// The dynamics stage is itself split into what depends on (q, dq) only (kinematics, friction,
// factorization) and the solve for the actuation. PlantData remembers the inputs of its last
// evaluation of each part and reuses a part whose inputs are bitwise the same: e.g. the first
// RK4 stage of plant_step after plant_forward at the same (q, dq) (the simulator's sensor
// sample) and plant_actuate with the same (t, q, dq, u) (its record of the applied torque)
// costs only the solve. The results are exactly those of a fresh evaluation (as long as nothing
// but these functions writes into PlantData's outputs). Within plant_step, the stages after the first
// skip the saturation when there are no faults and no disturbance (it depends on u only).
//
// Sources, one job each (src/plant/): plant_data.cpp (construction), expression_memo.hpp (the
// reuse of an expression's value), actuation.cpp (actuate + disturb), dynamics_stage.cpp
// (friction, factorization and solve, and the reuse of the (q, dq) part), integrator.cpp
// (plant_forward, RK4, semi-implicit Euler), diagnostics.cpp (system matrix, energy).
#include <Eigen/Core>
#include <vector>

#include "mrm/multibody/dynamics.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/plant/disturbance.hpp"
#include "mrm/plant/expression.hpp"
#include "mrm/plant/faults.hpp"
#include "mrm/plant/integrator.hpp"

namespace mrm {

// engine_warning: an engine other than ours (MuJoCo, mrm/simulation/plant_engine.hpp) warned.
enum class PlantStatus { ok = 0, non_finite, singular, engine_warning };
const char* to_string(PlantStatus s) noexcept;

struct PlantModel {
  Model model;
  DisturbanceSpec disturbance;                 // expressions as text; compiled into PlantData
  std::vector<FaultSpec> faults;               // in file order; applied in that order
  std::vector<NamedConstant> parameters = {};  // the scenario's parameters, known to every expression
};

struct PlantState {
  Eigen::VectorXd q;   // n, rad
  Eigen::VectorXd dq;  // n, rad/s
};

class PlantData;

namespace detail {
// A compiled expression's value, reused while the variables it reads (Expression::reads()) hold
// bitwise the same values, e.g. a disturbance of t alone at the two RK4 stages at t + h/2.
struct ExpressionMemo {
  std::vector<const double*> inputs;  // the variable slots the expression reads
  std::vector<double> last;           // their values at the last evaluation
  double value = 0.0;
  bool valid = false;
};

// PlantData's private state: per-joint constants, the compiled expressions and their variables,
// the keys of the reuse (the inputs of the last evaluation of each part) and the integrator's
// workspace. Only the plant's own functions reach it (src/plant/internal.hpp).
struct PlantInternal {
  Eigen::VectorXd gear, rotor, armature;     // n: gamma, I_m, I_m gamma^2
  Eigen::VectorXd kappa;                     // n: gamma I_m with rotor_coupling true, else 0
  std::vector<unsigned char> friction_kind;  // n: 0 viscous only, 1 no Stribeck term, 2 full

  bool state_valid = false;  // the (q, dq) part holds state_q, state_dq
  Eigen::VectorXd state_q, state_dq;
  bool actuation_valid = false;  // actuate + disturb hold actuation_t/q/dq/u
  double actuation_t = 0.0;
  Eigen::VectorXd actuation_q, actuation_dq, actuation_u;  // q, dq kept only if expressions_read_state
  bool expressions_read_state = false;                     // some expression reads theta or dtheta

  // Integrator workspace: RK4's k1 + 2 k2 + 2 k3 + k4 for q and dq, and the stage state.
  Eigen::VectorXd rk4_sum_q, rk4_sum_dq;
  PlantState stage;

  // Variables of the compiled expressions, written once per evaluation (see
  // plant_expression_variables()): time, and per joint theta, dtheta, tau (after saturation).
  double expr_t = 0.0;
  Eigen::VectorXd expr_theta, expr_dtheta, expr_tau;
  std::vector<Expression> disturbance_expr;  // n, or empty when the scenario has none
  std::vector<int> fault_expr_index;         // per fault: index into fault_expr, or -1
  std::vector<Expression> fault_expr;
  std::vector<ExpressionMemo> disturbance_memo, fault_memo;  // parallel to the two above
  // The expressions' values at the stage being computed (plant_actuate's two halves,
  // src/plant/actuation.hpp), and which fault expressions it reads (those of active faults).
  std::vector<double> disturbance_value, fault_value;  // parallel to disturbance_expr, fault_expr
  std::vector<unsigned char> fault_expr_wanted;        // parallel to fault_expr

  // Per fault (parallel to PlantModel::faults): a stuck fault's lock and its frozen torque
  // (motor side, N m), set at its first control instant >= at (plant_actuate), cleared by
  // plant_reset_faults.
  std::vector<unsigned char> stuck_locked;
  std::vector<double> stuck_value;
  bool has_stuck = false;
};

struct PlantAccess;  // defined in src/plant/internal.hpp
}  // namespace detail

class PlantData {
 public:
  // Compiles the model's expressions; throws InputError on a bad expression. Sizes everything.
  // Not copyable or movable: compiled expressions hold the addresses of their variables here.
  explicit PlantData(const PlantModel& pm);
  PlantData(const PlantData&) = delete;
  PlantData& operator=(const PlantData&) = delete;

  // The outputs below are for reading: they are written by the plant functions, and a reused
  // part (see above) leaves its outputs as they are. The reuse keys are private.
  DynamicsData dyn;  // kinematics, M or the ABA workspace: written by the dynamics stage

  // Written by the actuate stage (motor side, N m unless said):
  Eigen::VectorXd limit_min;          // n, true lower limit at t
  Eigen::VectorXd limit_max;          // n, true upper limit at t
  Eigen::VectorXd tau_sat;            // n, command after saturation at the true limits
  Eigen::VectorXd tau;                // n, applied torque after faults (never beyond the limits)
  Eigen::VectorXd phi;                // n, rad/s^2, acceleration-domain fault (Eq. 2)
  std::vector<unsigned char> failed;  // n, 1 where a `failure` fault is active
  // Written by the disturb stage:
  Eigen::VectorXd d;    // n, motor-side disturbance tau_id of Eq. (2)
  double d_time = 0.0;  // s, the time d was evaluated at
  // Written by the dynamics stage:
  Eigen::VectorXd friction;     // n, motor side f_i(dq_i)
  Eigen::VectorXd ddq;          // n, rad/s^2
  Eigen::VectorXd tau_s;        // n, JOINT side: what each torque sensor measures
  Eigen::VectorXd joint_force;  // n, link side gamma .* (tau - d - f + I_m gamma phi), N m

 private:
  friend struct detail::PlantAccess;
  detail::PlantInternal internal_;
};

// All stages at (t, q, dq) with held command u (motor side, N m). Fills pd.ddq, pd.tau_s, ...
PlantStatus plant_forward(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq, const Eigen::VectorXd& u) noexcept;

// Only the actuate and disturb stages at (t, q, dq) with command u: fills the limits, tau_sat,
// tau, phi and d, without the dynamics (for reporting what the actuators apply at t).
// control_instant: t is a control instant t_k and u the command u_k issued there (the
// simulator's actuate stage); a stuck fault active at t and not yet locked locks here at the
// torque it receives (faults.hpp, StuckActuator). Every other call (integrator stages, ours or an
// engine's) leaves the locks as they are.
void plant_actuate(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                   const Eigen::VectorXd& u, bool control_instant = false) noexcept;

// Clears the stuck faults' locks (a new run from t = 0); allocates nothing.
void plant_reset_faults(PlantData& pd) noexcept;

// Advances x from t by h with u held (RK4 or semi-implicit Euler). On return pd holds the
// outputs of the last stage evaluated (not of the new state).
PlantStatus plant_step(const PlantModel& pm, PlantData& pd, PlantState& x, double t, double h, const Eigen::VectorXd& u,
                       Integrator integrator) noexcept;

// The system matrix A(q) of the joint equations A q'' = gamma .* (tau - d - f + I_m gamma phi)
// - b(q, dq) - r(q, dq): A = M(q) + diag(I_m gamma^2), plus gamma_i I_m,i z_i . z_j at (i, j < i)
// with rotor_coupling true (Eq. 1 times gamma; then A is not symmetric, and r holds Eq. 1's
// rotor velocity products; r = 0 without coupling). The plant never forms A (it solves in
// O(n)); this is for analysis and tests. Writes pd.dyn's kinematics and M; allocates nothing when A
// is already n x n.
void plant_system_matrix(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, Eigen::MatrixXd& A) noexcept;

// Kinetic + potential energy of the link side plus the rotors' reflected kinetic energy
// 0.5 * sum I_m gamma^2 dq^2 (exact for rotor_coupling = false), J. A diagnostic: allocates.
double plant_energy(const PlantModel& pm, PlantData& pd, const PlantState& x) noexcept;

}  // namespace mrm
