#pragma once
// One joint module's processor: QEMU running the module's firmware (firmware/joint_main.c),
// talked to over the byte stream of mrm/pil/link.h on QEMU's semihosting console (its stdin and
// stdout, pipes of this process; why: docs/embedded.md). Started through ChildProcess, so it dies
// with this process and a firmware that stops answering is an error after the timeout, never a
// hang.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrm/controllers/joint_controller.h"
#include "mrm/controllers/joint_controller.hpp"
#include "mrm/core/source_location.hpp"
#include "mrm/pil/link.h"
#include "mrm/pil/target.hpp"

// The emulator's process (mrm/core/child_process.hpp: started from an argument vector, never a
// shell).
namespace mrm::core {
class ChildProcess;
enum class IoStatus : int;
}  // namespace mrm::core

namespace mrm::pil {

using core::ChildProcess;
using core::IoStatus;

// A module's link failed during a run (no answer within the timeout, the emulator exited, a
// garbled reply). The message names the joint.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EmulatorOptions {
  double timeout_s = 10.0;  // s of wall time for an answer (a start takes ~0.1 s; a frame ~40 us)
  int icount_shift = 7;     // QEMU -icount shift: one instruction = 2^shift ns; 7 counts them exactly
  std::string qemu;         // empty: qemu_program()
};

struct UpdateReply {
  mrm_jc_status status = MRM_JC_OK;
  double u = 0.0;             // N m, motor side (the target's precision, widened)
  double instructions = 0.0;  // of this mrm_jc_update, from the emulator's instruction clock
};

class JointEmulator {
 public:
  // Starts QEMU with `image` on `target`'s machine and reads the firmware's hello. `name` names
  // the module in messages ("joint 2"). Throws InputError at `where` when the image does not
  // start as a joint firmware for this target (QEMU exits or says nothing: its stderr's first
  // line in the message; a hello of another precision or version), LinkError otherwise.
  JointEmulator(const Target& target, const std::string& image, std::string name, const EmulatorOptions& options,
                const SourceLocation& where);
  ~JointEmulator();
  JointEmulator(const JointEmulator&) = delete;
  JointEmulator& operator=(const JointEmulator&) = delete;

  // Sends the module's controller config and waits for the firmware's answer (MRM_JC_OK, or the
  // status and problem of mrm_jc_init). Throws LinkError when it does not answer.
  mrm_link_config_reply configure(const mrm_jc_config& config);
  // The same with a config compiled into the image (an export-firmware header), by its index.
  mrm_link_config_reply configure_builtin(std::uint32_t index);

  // The frames of a run; they allocate and throw nothing: false on a failure, error() says what.
  bool reset(const JointSignals& initial) noexcept;
  bool send_update(const JointSignals& in, double dt) noexcept;  // the answer: receive_update()
  bool receive_update(UpdateReply& reply) noexcept;
  // Many updates at once, pipelined (the replay of a trace): the requests are written while the
  // answers are read. Throws LinkError.
  void updates(const std::vector<JointSignals>& in, double dt, std::vector<UpdateReply>& out);

  // Ends the firmware (EXIT) and waits for QEMU to exit: LinkError unless it exits with 0.
  void finish();

  const std::string& name() const noexcept { return name_; }
  const std::string& error() const noexcept { return error_; }
  const mrm_link_hello& hello() const noexcept { return hello_; }
  const Target& target() const noexcept { return target_; }
  // The emulator's command line, for the record.
  const std::vector<std::string>& command() const noexcept { return argv_; }

 private:
  std::size_t encode_signals(std::uint32_t kind, const JointSignals& s, double dt, unsigned char* frame) noexcept;
  bool decode_reply(const unsigned char* bytes, std::uint32_t seq, UpdateReply& reply) noexcept;
  std::string describe_failure(IoStatus s, const char* waiting_for);
  double instructions(std::uint32_t ticks) const noexcept;
  mrm_link_config_reply config_exchange(const unsigned char* frame, std::size_t n);

  Target target_;
  std::string name_;
  EmulatorOptions options_;
  std::vector<std::string> argv_;
  std::unique_ptr<ChildProcess> qemu_;
  mrm_link_hello hello_{};
  std::uint32_t seq_ = 0;
  std::size_t reply_size_ = 0;
  std::string error_;
};

}  // namespace mrm::pil
