#pragma once
// The arm's controller interface. DecentralizedController runs one JointController per module
// (joint_controller.hpp) and is the only code that slices the arm's signals. Centralized
// controllers (e.g. computed torque with the exact model) implement ArmController directly and
// are labelled as such.
//
// Real-time contract: after construction, reset() and update() allocate nothing, throw nothing,
// lock nothing and print nothing.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/joint_controller.hpp"
#include "mrm/controllers/nn_itsmc.hpp"

namespace mrm {

// What the whole arm's signals are at a control instant (sensor values, references).
struct ArmSignals {
  double t = 0.0;
  Eigen::Ref<const Eigen::VectorXd> q;      // rad
  Eigen::Ref<const Eigen::VectorXd> dq;     // rad/s
  Eigen::Ref<const Eigen::VectorXd> tau_s;  // N m, joint side
  Eigen::Ref<const Eigen::VectorXd> q_ref;
  Eigen::Ref<const Eigen::VectorXd> dq_ref;
  Eigen::Ref<const Eigen::VectorXd> ddq_ref;
};

// Module i's own signals out of the arm's, with its own last command: the one place the arm's
// signals are sliced (DecentralizedController, and the PIL's EmulatedArmController).
JointSignals joint_signals_of(const ArmSignals& in, int i, double u_prev) noexcept;

class ArmController {
 public:
  virtual ~ArmController() = default;
  virtual int dof() const noexcept = 0;
  virtual bool decentralized() const noexcept = 0;
  virtual void reset(const ArmSignals& initial) noexcept = 0;
  // u: MOTOR-side commands, N m, size dof(). Same dt contract as JointController::update.
  virtual ControlStatus update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept = 0;
  // Per-joint diagnostic names (the same for every joint), and their values.
  virtual std::vector<std::string> diagnostic_names() const { return {}; }
  virtual double diagnostic(int /*k*/, int /*joint*/) const noexcept { return 0.0; }
};

// One JointController per module; hands each only its own signals.
class DecentralizedController final : public ArmController {
 public:
  explicit DecentralizedController(std::vector<std::unique_ptr<JointController>> joints);
  int dof() const noexcept override { return static_cast<int>(joints_.size()); }
  bool decentralized() const noexcept override { return true; }
  void reset(const ArmSignals& initial) noexcept override;
  ControlStatus update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept override;
  std::vector<std::string> diagnostic_names() const override;
  double diagnostic(int k, int joint) const noexcept override;
  JointController& joint(int i) { return *joints_[static_cast<std::size_t>(i)]; }

 private:
  JointSignals slice(const ArmSignals& in, int i) const noexcept;
  std::vector<std::unique_ptr<JointController>> joints_;
  Eigen::VectorXd u_prev_;
  // When every joint runs nn_itsmc, update() runs them in lockstep
  // (NnItsmcJointController::update_lockstep: the same bits, their solves interleaved); the
  // scratch it needs, sized at construction.
  std::vector<NnItsmcJointController*> lockstep_;
  std::vector<NnItsmcJoint<double>*> lockstep_laws_;
  std::vector<JointSignals> lockstep_in_;
  std::vector<double> lockstep_u_;
  std::vector<ControlStatus> lockstep_status_;
};

}  // namespace mrm
