#pragma once
// Computed-torque control with the EXACT model: CENTRALIZED (decentralized() == false). A
// reference for what a model-based controller with full knowledge of the arm reaches; it uses
// neither the torque sensors nor anything the plant hides (faults, disturbances, true limits).
//
//   a     = ddq_d - kd de - kp e                                           (per joint)
//   tau_j = M(q) a + C(q, dq) dq + G(q)                       (rnea(), link side, N m)
//           + I_m gamma^2 a_i + gamma f_i(dq_i)                (reflected rotor inertia, friction)
//           + gamma I_m ( sum_{j<i} z_i^T z_j a_j + sum_{k<j<i} z_i^T (z_k x z_j) dq_k dq_j )
//                                               (rotor coupling of Eq. 1, if model.rotor_coupling)
//   u_i   = tau_j,i / gamma_i                                           (MOTOR side, N m)
// i.e. paper Eq. (1) multiplied by gamma, with the link-side torque tau_s = M a + C dq + G, solved
// for the motor torque that produces q_dd = a.
#include <array>
#include <memory>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/multibody/dynamics.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/gain_reader.hpp"

namespace mrm {

struct ComputedTorqueGains {
  double kp = 900.0;  // 1/s^2
  double kd = 60.0;   // 1/s

  // Not in the paper: its preset `paper` is these defaults.
  static ComputedTorqueGains paper() { return {}; }
  GainProblem validate() const;
  static const std::array<GainField<ComputedTorqueGains>, 2>& fields();
};

// u_i = [ (M(q) a + C dq + G)_i + I_m gamma^2 a_i + gamma f_i(dq_i) + gamma I_m (rotor coupling)_i ] / gamma_i,
// a = ddq_d - kd de - kp e. Centralized: needs every joint's signals and the whole model.
class ComputedTorqueController final : public ArmController {
 public:
  // gains: one per joint. Keeps its own copy of the model and preallocated workspaces.
  ComputedTorqueController(const Model& model, const std::vector<ComputedTorqueGains>& gains);
  int dof() const noexcept override { return n_; }
  bool decentralized() const noexcept override { return false; }
  void reset(const ArmSignals& initial) noexcept override;
  ControlStatus update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept override;

 private:
  Model model_;
  int n_;
  DynamicsData data_;
  Eigen::VectorXd kp_, kd_, q_, dq_, a_, tau_;
};

std::unique_ptr<ArmController> make_computed_torque_controller(const ControllerSpec& spec,
                                                               const ControllerContext& ctx);

}  // namespace mrm
