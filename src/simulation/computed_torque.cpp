#include "mrm/simulation/computed_torque.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include "../realtime_violation.hpp"

namespace mrm {

const std::array<GainField<ComputedTorqueGains>, 2>& ComputedTorqueGains::fields() {
  using G = ComputedTorqueGains;
  static const std::array<GainField<G>, 2> f = {{
      {"kp", &G::kp, "1/s^2"},
      {"kd", &G::kd, "1/s"},
  }};
  return f;
}

GainProblem ComputedTorqueGains::validate() const {
  if (!(std::isfinite(kp) && kp >= 0.0)) return {"kp", "a finite number >= 0", ""};
  if (!(std::isfinite(kd) && kd >= 0.0)) return {"kd", "a finite number >= 0", ""};
  return {};
}

ComputedTorqueController::ComputedTorqueController(const Model& model, const std::vector<ComputedTorqueGains>& gains)
    : model_(model), n_(model.dof()), data_(model_) {
  if (static_cast<int>(gains.size()) != n_)
    throw std::invalid_argument("computed_torque: one gain set per joint expected");
  kp_.resize(n_);
  kd_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    const ComputedTorqueGains& g = gains[static_cast<std::size_t>(i)];
    if (const GainProblem p = g.validate())
      throw std::invalid_argument("computed_torque: gain " + p.gain + ": " + p.expected);
    kp_[i] = g.kp;
    kd_[i] = g.kd;
  }
  q_ = Eigen::VectorXd::Zero(n_);
  dq_ = Eigen::VectorXd::Zero(n_);
  a_ = Eigen::VectorXd::Zero(n_);
  tau_ = Eigen::VectorXd::Zero(n_);
}

void ComputedTorqueController::reset(const ArmSignals& /*initial*/) noexcept {}

ControlStatus ComputedTorqueController::update(const ArmSignals& in, double dt,
                                               Eigen::Ref<Eigen::VectorXd> u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  // Same-size assignments into preallocated vectors: no allocation.
  q_ = in.q;
  dq_ = in.dq;
  for (int i = 0; i < n_; ++i)
    a_[i] = in.ddq_ref[i] - kd_[i] * (in.dq[i] - in.dq_ref[i]) - kp_[i] * (in.q[i] - in.q_ref[i]);
  forward_kinematics(model_, data_, q_);
  rnea(model_, data_, dq_, a_, 1.0, tau_);  // link side: M a + C dq + G
  for (int i = 0; i < n_; ++i) {
    const JointModule& m = model_.modules[static_cast<std::size_t>(i)];
    const double gamma = m.gear_ratio;
    double motor = m.rotor_inertia * gamma * a_[i] + friction_torque(m.friction, dq_[i]);  // motor side
    if (model_.rotor_coupling) {
      // Eq. (1): the rotor also turns with the preceding joints.
      motor += m.rotor_inertia * rotor_coupling_acceleration(data_, i, a_, dq_);
    }
    u[i] = motor + tau_[i] / gamma;
  }
  if (!u.allFinite()) {
    u.setZero();
    return ControlStatus::non_finite;
  }
  return ControlStatus::ok;
}

std::unique_ptr<ArmController> make_computed_torque_controller(const ControllerSpec& spec,
                                                               const ControllerContext& ctx) {
  require_reference(spec, ctx.has_reference);
  const int n = ctx.model.dof();
  GainReader reader(spec, "computed_torque", n, ctx.resolved);
  std::vector<ComputedTorqueGains> gains(static_cast<std::size_t>(n), preset_gains<ComputedTorqueGains>(spec));
  reader.apply(ComputedTorqueGains::fields(), gains);
  reader.reject_unknown();
  for (int i = 0; i < n; ++i)
    if (const GainProblem p = gains[static_cast<std::size_t>(i)].validate()) reader.fail(p, i);
  return std::make_unique<ComputedTorqueController>(ctx.model, gains);
}

}  // namespace mrm
