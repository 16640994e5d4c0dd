#include "mrm/pil/joint_emulator.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <cstring>
#include <filesystem>

#include "mrm/core/child_process.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm::pil {

namespace {

// The link's byte layouts, the same on the firmware's side (AArch32) and here (x86-64).
static_assert(sizeof(mrm_link_hello) == 32 && sizeof(mrm_link_header) == 8);
static_assert(sizeof(mrm_link_config_reply) == 8 + 48 + 96);
static_assert(sizeof(mrm_jc_config) == 256);
// The signals frame and the reply in the target's precision R (this build's mrm_jc_real is double).
template <class R>
struct Signals {
  R dt, t, q, dq, tau_s, q_ref, dq_ref, ddq_ref, u_prev;
};
template <class R>
struct Reply {
  std::int32_t status;
  std::uint32_t seq;
  std::uint32_t ticks;
  std::uint32_t reserved;
  R u;
};
static_assert(sizeof(Signals<double>) == sizeof(mrm_link_signals) && sizeof(Signals<float>) == 36);
static_assert(sizeof(Reply<double>) == sizeof(mrm_link_reply) && sizeof(Reply<float>) == 20);
static_assert(offsetof(mrm_link_reply, u) == offsetof(Reply<double>, u));

constexpr std::size_t kMaxFrame = sizeof(mrm_link_header) + sizeof(Signals<double>);

std::string first_line(const std::string& text) {
  std::string t = text.substr(0, text.find('\n'));
  while (!t.empty() && (t.back() == '\r' || t.back() == ' ')) t.pop_back();
  return t;
}

template <class R>
std::size_t encode(std::uint32_t kind, std::uint32_t seq, const JointSignals& s, double dt, unsigned char* frame) {
  const mrm_link_header h{kind, seq};
  const Signals<R> p{static_cast<R>(dt),       static_cast<R>(s.t),       static_cast<R>(s.q),
                     static_cast<R>(s.dq),     static_cast<R>(s.tau_s),   static_cast<R>(s.q_ref),
                     static_cast<R>(s.dq_ref), static_cast<R>(s.ddq_ref), static_cast<R>(s.u_prev)};
  std::memcpy(frame, &h, sizeof h);
  std::memcpy(frame + sizeof h, &p, sizeof p);
  return sizeof h + sizeof p;
}

template <class R>
void decode(const unsigned char* bytes, std::int32_t& status, std::uint32_t& seq, std::uint32_t& ticks, double& u) {
  Reply<R> r;
  std::memcpy(&r, bytes, sizeof r);
  status = r.status;
  seq = r.seq;
  ticks = r.ticks;
  u = static_cast<double>(r.u);
}

}  // namespace

JointEmulator::JointEmulator(const Target& target, const std::string& image, std::string name,
                             const EmulatorOptions& options, const SourceLocation& where)
    : target_(target),
      name_(std::move(name)),
      options_(options),
      reply_size_(target.real_size == 4 ? sizeof(Reply<float>) : sizeof(Reply<double>)) {
  argv_ = {options.qemu.empty() ? qemu_program() : options.qemu,
           "-M",
           target.machine,
           "-display",
           "none",
           "-monitor",
           "none",
           "-serial",
           "none",  // not -nographic: its console would read our stdin too
           "-semihosting-config",
           "enable=on,target=native",
           "-icount",
           "shift=" + std::to_string(options.icount_shift),
           "-kernel",
           image};
  core::ChildOptions child;
  child.name = name_ + "'s emulator";
  try {
    qemu_ = std::make_unique<ChildProcess>(argv_, child);
  } catch (const std::runtime_error& e) {
    throw InputError(SourceLocation{"command line", 0, "qemu"},
                     std::string("an emulator to run (install qemu-system-arm, or set MRM_QEMU): ") + e.what());
  }
  const std::string image_name = std::filesystem::path(image).filename().string();
  const IoStatus s = qemu_->read_exact(&hello_, sizeof hello_, ChildProcess::deadline_in(options_.timeout_s));
  if (s != IoStatus::ok) {
    const ChildProcess::Exit e = qemu_->wait(ChildProcess::deadline_in(s == IoStatus::closed ? 2.0 : 0.0));
    const std::string said = first_line(qemu_->stderr_tail());
    throw InputError(where, fmt::format("a joint firmware image for the {} ({}): {} did not start as one ({}; {}{})",
                                        target.name, target.machine, image_name,
                                        s == IoStatus::timeout ? "no hello within the timeout" : "QEMU ended it",
                                        ChildProcess::describe(e), said.empty() ? "" : ": " + said));
  }
  if (hello_.magic != MRM_LINK_MAGIC || hello_.version != MRM_LINK_VERSION)
    throw InputError(where, fmt::format("a joint firmware image of link version {}: {} answers with another protocol",
                                        MRM_LINK_VERSION, image_name));
  if (hello_.abi_version != MRM_JC_ABI_VERSION)
    throw InputError(where, fmt::format("a firmware built with the controller ABI {} (this mrm-ftc's): {} has ABI {}",
                                        MRM_JC_ABI_VERSION, image_name, hello_.abi_version));
  if (static_cast<int>(hello_.real_size) != target.real_size)
    throw InputError(
        where, fmt::format("a {} firmware computing in {} ({} bytes): {} computes with {}-byte reals", target.name,
                           target.real_size == 4 ? "float" : "double", target.real_size, image_name, hello_.real_size));
}

JointEmulator::~JointEmulator() = default;  // ChildProcess kills a QEMU that still runs

double JointEmulator::instructions(std::uint32_t ticks) const noexcept {
  // The timer counts 25 MHz of virtual time: 40 ns a tick; one instruction is 2^shift ns.
  const double t = static_cast<double>(ticks) - static_cast<double>(hello_.timer_overhead);
  return t * 40.0 / static_cast<double>(1u << options_.icount_shift);
}

std::string JointEmulator::describe_failure(IoStatus s, const char* waiting_for) {
  if (s == IoStatus::timeout)
    return fmt::format("{}'s firmware stopped answering: no {} within {} s ({} on {})", name_, waiting_for,
                       options_.timeout_s, target_.cpu, target_.machine);
  const ChildProcess::Exit e = qemu_->wait(ChildProcess::deadline_in(2.0));
  const std::string said = first_line(qemu_->stderr_tail());
  return fmt::format("{}'s emulator ended while waiting for its {} ({}{})", name_, waiting_for,
                     ChildProcess::describe(e), said.empty() ? "" : ": " + said);
}

mrm_link_config_reply JointEmulator::config_exchange(const unsigned char* frame, std::size_t n) {
  mrm_link_config_reply reply{};
  const auto deadline = ChildProcess::deadline_in(options_.timeout_s);
  IoStatus s = qemu_->write_all(frame, n, deadline);
  if (s == IoStatus::ok) s = qemu_->read_exact(&reply, sizeof reply, deadline);
  if (s != IoStatus::ok) throw LinkError(describe_failure(s, "answer to its config"));
  if (reply.seq != seq_) throw LinkError(name_ + "'s firmware answered its config out of sequence");
  reply.gain[sizeof reply.gain - 1] = 0;
  reply.expected[sizeof reply.expected - 1] = 0;
  return reply;
}

mrm_link_config_reply JointEmulator::configure(const mrm_jc_config& config) {
  unsigned char frame[sizeof(mrm_link_header) + sizeof(mrm_jc_config)];
  const mrm_link_header h{MRM_LINK_CONFIG, ++seq_};
  std::memcpy(frame, &h, sizeof h);
  std::memcpy(frame + sizeof h, &config, sizeof config);
  return config_exchange(frame, sizeof frame);
}

mrm_link_config_reply JointEmulator::configure_builtin(std::uint32_t index) {
  unsigned char frame[sizeof(mrm_link_header) + sizeof(std::uint32_t)];
  const mrm_link_header h{MRM_LINK_CONFIG_BUILTIN, ++seq_};
  std::memcpy(frame, &h, sizeof h);
  std::memcpy(frame + sizeof h, &index, sizeof index);
  return config_exchange(frame, sizeof frame);
}

std::size_t JointEmulator::encode_signals(std::uint32_t kind, const JointSignals& s, double dt,
                                          unsigned char* frame) noexcept {
  return target_.real_size == 4 ? encode<float>(kind, ++seq_, s, dt, frame)
                                : encode<double>(kind, ++seq_, s, dt, frame);
}

bool JointEmulator::decode_reply(const unsigned char* bytes, std::uint32_t seq, UpdateReply& reply) noexcept {
  std::int32_t status = 0;
  std::uint32_t got_seq = 0, ticks = 0;
  double u = 0.0;
  if (target_.real_size == 4)
    decode<float>(bytes, status, got_seq, ticks, u);
  else
    decode<double>(bytes, status, got_seq, ticks, u);
  if (got_seq != seq) {
    try {
      error_ = fmt::format("{}'s firmware answered frame {} with frame {}'s number", name_, seq, got_seq);
    } catch (...) {
    }
    return false;
  }
  reply.status = status;
  reply.u = u;
  reply.instructions = instructions(ticks);
  return true;
}

bool JointEmulator::reset(const JointSignals& initial) noexcept {
  unsigned char frame[kMaxFrame];
  const std::size_t n = encode_signals(MRM_LINK_RESET, initial, 0.0, frame);
  const auto deadline = ChildProcess::deadline_in(options_.timeout_s);
  IoStatus s = qemu_->write_all(frame, n, deadline);
  unsigned char bytes[sizeof(Reply<double>)];
  if (s == IoStatus::ok) s = qemu_->read_exact(bytes, reply_size_, deadline);
  try {
    if (s != IoStatus::ok) {
      error_ = describe_failure(s, "answer to its reset");
      return false;
    }
  } catch (...) {
    return false;
  }
  UpdateReply r;
  if (!decode_reply(bytes, seq_, r)) return false;
  if (r.status != MRM_JC_OK) {
    try {
      error_ = fmt::format("{}'s firmware refused its reset (status {}: was it configured?)", name_, r.status);
    } catch (...) {
    }
    return false;
  }
  return true;
}

bool JointEmulator::send_update(const JointSignals& in, double dt) noexcept {
  unsigned char frame[kMaxFrame];
  const std::size_t n = encode_signals(MRM_LINK_UPDATE, in, dt, frame);
  const IoStatus s = qemu_->write_all(frame, n, ChildProcess::deadline_in(options_.timeout_s));
  if (s == IoStatus::ok) return true;
  try {
    error_ = describe_failure(s, "next frame to be taken");
  } catch (...) {
  }
  return false;
}

bool JointEmulator::receive_update(UpdateReply& reply) noexcept {
  unsigned char bytes[sizeof(Reply<double>)];
  const IoStatus s = qemu_->read_exact(bytes, reply_size_, ChildProcess::deadline_in(options_.timeout_s));
  if (s != IoStatus::ok) {
    try {
      error_ = describe_failure(s, "command");
    } catch (...) {
    }
    return false;
  }
  return decode_reply(bytes, seq_, reply);
}

void JointEmulator::updates(const std::vector<JointSignals>& in, double dt, std::vector<UpdateReply>& out) {
  out.resize(in.size());
  constexpr std::size_t kChunk = 512;  // frames in flight: ~40 KB requests, well below the pipes' room with replies
  std::vector<unsigned char> frames(kChunk * kMaxFrame), replies(kChunk * sizeof(Reply<double>));
  for (std::size_t start = 0; start < in.size(); start += kChunk) {
    const std::size_t count = std::min(kChunk, in.size() - start);
    const std::uint32_t first_seq = seq_ + 1;
    std::size_t bytes = 0;
    for (std::size_t k = 0; k < count; ++k)
      bytes += encode_signals(MRM_LINK_UPDATE, in[start + k], dt, frames.data() + bytes);
    const IoStatus s = qemu_->exchange(frames.data(), bytes, replies.data(), count * reply_size_,
                                       ChildProcess::deadline_in(options_.timeout_s));
    if (s != IoStatus::ok) throw LinkError(describe_failure(s, "commands"));
    for (std::size_t k = 0; k < count; ++k)
      if (!decode_reply(replies.data() + k * reply_size_, first_seq + static_cast<std::uint32_t>(k), out[start + k]))
        throw LinkError(error_);
  }
}

void JointEmulator::finish() {
  const mrm_link_header h{MRM_LINK_EXIT, ++seq_};
  const IoStatus s = qemu_->write_all(&h, sizeof h, ChildProcess::deadline_in(options_.timeout_s));
  qemu_->close_stdin();
  const ChildProcess::Exit e = qemu_->wait(ChildProcess::deadline_in(options_.timeout_s));
  if (s != IoStatus::ok || e.signal != 0 || e.code != 0)
    throw LinkError(fmt::format("{}'s emulator did not end cleanly ({})", name_, ChildProcess::describe(e)));
}

}  // namespace mrm::pil
