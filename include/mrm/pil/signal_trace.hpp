#pragma once
// A joint module's recorded signals: every control period's JointSignals of one joint and the
// command the host's controller gave for them, with that module's controller config, as the
// replay in the emulator reads them (replay.hpp). `mrm-ftc simulate --record-signals` writes one
// file per joint, DIR/signals/joint_I.bin.
//
// File format (little-endian): a 312-byte header
//   char magic[8] = "MRMSIG1\0"; uint32 version = 1; uint32 joint (1-based); uint32 dof;
//   uint32 has_config (0: the controller has no firmware form); double control_period (s);
//   double reserved; mrm_jc_config config (256 bytes; real_size 8, the host's),
//   char controller[16] (the type, NUL-padded)
// then one 80-byte record per control period:
//   double t, q, dq, tau_s, q_ref, dq_ref, ddq_ref, u_prev, u; int32 status; int32 reserved
// (rad, rad/s, N m joint side for tau_s, N m motor side for u_prev and u; status a ControlStatus).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/controllers/joint_controller.h"
#include "mrm/output/output_transaction.hpp"

namespace mrm::pil {

struct SignalRecord {
  JointSignals signals;
  double u = 0.0;  // the host's command, N m motor side
  ControlStatus status = ControlStatus::ok;
};

struct SignalTrace {
  int joint = 0;  // 1-based
  int dof = 0;
  bool has_config = false;
  mrm_jc_config config{};
  std::string controller;
  double control_period = 0.0;
  std::vector<SignalRecord> records;
};

// Reads a trace file; InputError at `path` for a file that is not one (with what is wrong).
SignalTrace read_signal_trace(const std::string& path);
void write_signal_trace(const SignalTrace& trace, const std::string& path);

// An ArmController that runs another and keeps, every period, each joint's signals (as the
// decentralized controller slices them: u_prev is the joint's last command) and commands, in
// memory reserved at construction for `periods` + 1 periods (no allocation in update(); the
// records past that are dropped and counted). write() puts them into the transaction.
class SignalRecorder final : public ArmController {
 public:
  // configs: the joints' firmware configs (empty: the controller has none).
  SignalRecorder(std::unique_ptr<ArmController> inner, long periods, double control_period,
                 const std::string& controller, std::vector<mrm_jc_config> configs);
  int dof() const noexcept override { return inner_->dof(); }
  bool decentralized() const noexcept override { return inner_->decentralized(); }
  void reset(const ArmSignals& initial) noexcept override;
  ControlStatus update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept override;
  std::vector<std::string> diagnostic_names() const override { return inner_->diagnostic_names(); }
  double diagnostic(int k, int joint) const noexcept override { return inner_->diagnostic(k, joint); }

  // The controller's type and its joints' firmware configs (empty: it has no firmware form), for
  // the files' headers; known only once the simulator is built.
  void set_controller(const std::string& type, const std::vector<mrm_jc_config>& configs);
  // Writes PREFIX/joint_I.bin for every joint; returns their names (relative to the transaction).
  std::vector<std::string> write(OutputTransaction& out, const std::string& prefix) const;

 private:
  std::unique_ptr<ArmController> inner_;
  std::vector<SignalTrace> traces_;
  std::size_t capacity_;
  Eigen::VectorXd u_prev_;
};

}  // namespace mrm::pil
