#pragma once
// The arm's controller when every joint module's controller runs on its own emulated processor:
// an ArmController (decentralized) whose update sends each module only its own signals over its
// own link (joint_emulator.hpp) and applies the commands that come back. The simulator runs it
// like any controller (processor-in-the-loop, pil_run.hpp).
//
// What the hardware forces on a designer, as options:
//  - delay_periods = 1: the command computed from the signals at t_k is applied at t_{k+1}
//    (the computation takes the period); until the first one arrives the drive holds 0;
//  - lost_frames = p: each module's frame of each period is lost with probability p (drawn from
//    a generator seeded with `seed`, the same run after run): the module does not run that
//    period and its drive holds the last command; its next update covers the time since its last
//    one (dt = the periods since then, its own clock).
// The signals a module gets carry u_prev = the command it computed last.
//
// Real time: after construction update() allocates nothing; it makes system calls (the link).
// A module that stops answering (timeout), whose emulator ends, or that answers garbled makes
// update() return ControlStatus::failed and error() name the joint and the time.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/pil/joint_emulator.hpp"

namespace mrm::pil {

struct LinkOptions {
  int delay_periods = 0;     // 0 or 1
  double lost_frames = 0.0;  // probability per module and period, in [0, 1)
  std::uint64_t seed = 1;    // of the lost frames' draws
};

// Per module: what its processor did.
struct ModuleStats {
  long updates = 0;  // frames it computed
  long lost = 0;     // frames lost on the way to it
  double instructions_sum = 0.0;
  double instructions_max = 0.0;
  double instructions_min = 0.0;
  double mean_instructions() const noexcept {
    return updates > 0 ? instructions_sum / static_cast<double>(updates) : 0.0;
  }
};

class EmulatedArmController final : public ArmController {
 public:
  // One configured emulator per joint (index = joint); control_period in s.
  EmulatedArmController(std::vector<std::unique_ptr<JointEmulator>> joints, double control_period,
                        const LinkOptions& options);
  int dof() const noexcept override { return static_cast<int>(joints_.size()); }
  bool decentralized() const noexcept override { return true; }
  void reset(const ArmSignals& initial) noexcept override;
  ControlStatus update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept override;

  // Empty until a module failed; then what happened, naming the joint and the time.
  const std::string& error() const noexcept { return error_; }
  const std::vector<ModuleStats>& stats() const noexcept { return stats_; }
  // Ends every module's firmware (JointEmulator::finish); throws LinkError for the first that
  // does not end cleanly.
  void finish();
  JointEmulator& joint(int i) { return *joints_[static_cast<std::size_t>(i)]; }
  double control_period() const noexcept { return period_; }  // s

 private:
  JointSignals slice(const ArmSignals& in, int i) const noexcept;
  void fail(int joint, double t) noexcept;

  std::vector<std::unique_ptr<JointEmulator>> joints_;
  double period_;
  LinkOptions options_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  long k_ = 0;                     // the period being computed
  std::vector<double> computed_;   // the last command each module computed (u_prev)
  std::vector<double> applied_;    // what each drive applies (held)
  std::vector<double> pending_;    // delay_periods = 1: the command to apply next period
  std::vector<long> last_update_;  // the period of each module's last update
  std::vector<char> lost_;         // this period
  std::vector<ModuleStats> stats_;
  std::string error_;
};

}  // namespace mrm::pil
