#include "mrm/controllers/arm_controller.hpp"

#include <stdexcept>

namespace mrm {

const char* to_string(ControlStatus s) noexcept {
  switch (s) {
    case ControlStatus::ok:
      return "ok";
    case ControlStatus::invalid_period:
      return "invalid_period";
    case ControlStatus::non_finite:
      return "non_finite";
    case ControlStatus::failed:
      return "failed";
  }
  return "unknown";
}

DecentralizedController::DecentralizedController(std::vector<std::unique_ptr<JointController>> joints)
    : joints_(std::move(joints)), u_prev_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()))) {
  for (const auto& j : joints_)
    if (!j) throw std::invalid_argument("DecentralizedController: null joint controller");
  for (const auto& j : joints_) {
    auto* nn = dynamic_cast<NnItsmcJointController*>(j.get());
    if (nn == nullptr) {
      lockstep_.clear();
      break;
    }
    lockstep_.push_back(nn);
  }
  if (lockstep_.size() < 2) {
    lockstep_.clear();
    return;
  }
  lockstep_laws_.assign(lockstep_.size(), nullptr);
  lockstep_in_.assign(lockstep_.size(), JointSignals{});
  lockstep_u_.assign(lockstep_.size(), 0.0);
  lockstep_status_.assign(lockstep_.size(), ControlStatus::ok);
}

JointSignals joint_signals_of(const ArmSignals& in, int i, double u_prev) noexcept {
  JointSignals s;
  s.t = in.t;
  s.q = in.q[i];
  s.dq = in.dq[i];
  s.tau_s = in.tau_s[i];
  s.q_ref = in.q_ref[i];
  s.dq_ref = in.dq_ref[i];
  s.ddq_ref = in.ddq_ref[i];
  s.u_prev = u_prev;
  return s;
}

JointSignals DecentralizedController::slice(const ArmSignals& in, int i) const noexcept {
  return joint_signals_of(in, i, u_prev_[i]);
}

void DecentralizedController::reset(const ArmSignals& initial) noexcept {
  u_prev_.setZero();
  for (int i = 0; i < dof(); ++i) joints_[static_cast<std::size_t>(i)]->reset(slice(initial, i));
}

ControlStatus DecentralizedController::update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept {
  ControlStatus worst = ControlStatus::ok;
  if (!lockstep_.empty()) {
    for (int i = 0; i < dof(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      lockstep_in_[k] = slice(in, i);
      lockstep_u_[k] = u_prev_[i];
    }
    NnItsmcJointController::update_lockstep(lockstep_.data(), lockstep_laws_.data(), lockstep_in_.data(), dof(), dt,
                                            lockstep_u_.data(), lockstep_status_.data());
    for (int i = 0; i < dof(); ++i) {
      const auto k = static_cast<std::size_t>(i);
      const ControlStatus st = lockstep_status_[k];
      if (st != ControlStatus::ok && worst == ControlStatus::ok) worst = st;
      u[i] = lockstep_u_[k];
      u_prev_[i] = lockstep_u_[k];
    }
    return worst;
  }
  for (int i = 0; i < dof(); ++i) {
    double ui = u_prev_[i];
    const ControlStatus st = joints_[static_cast<std::size_t>(i)]->update(slice(in, i), dt, ui);
    if (st != ControlStatus::ok && worst == ControlStatus::ok) worst = st;
    u[i] = ui;
    u_prev_[i] = ui;
  }
  return worst;
}

std::vector<std::string> DecentralizedController::diagnostic_names() const {
  std::vector<std::string> names;
  if (joints_.empty()) return names;
  for (int k = 0; k < joints_[0]->diagnostic_count(); ++k) names.emplace_back(joints_[0]->diagnostic_name(k));
  return names;
}

double DecentralizedController::diagnostic(int k, int joint) const noexcept {
  return joints_[static_cast<std::size_t>(joint)]->diagnostic(k);
}

}  // namespace mrm
