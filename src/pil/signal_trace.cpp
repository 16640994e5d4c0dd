#include "mrm/pil/signal_trace.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"

namespace mrm::pil {

namespace {

constexpr char kMagic[8] = {'M', 'R', 'M', 'S', 'I', 'G', '1', '\0'};
constexpr std::uint32_t kVersion = 1;

struct Header {
  char magic[8];
  std::uint32_t version, joint, dof, has_config;
  double control_period, reserved;
  mrm_jc_config config;
  char controller[16];
};
static_assert(sizeof(Header) == 312);

struct Record {
  double t, q, dq, tau_s, q_ref, dq_ref, ddq_ref, u_prev, u;
  std::int32_t status, reserved;
};
static_assert(sizeof(Record) == 80);

}  // namespace

SignalTrace read_signal_trace(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "", "a signal trace file (it cannot be read)");
  Header h;
  if (!f.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0)
    throw InputError(path, 0, "", "a signal trace (mrm-ftc simulate --record-signals): this file is not one");
  if (h.version != kVersion)
    throw InputError(path, 0, "", fmt::format("a signal trace of version {} (got version {})", kVersion, h.version));
  SignalTrace t;
  t.joint = static_cast<int>(h.joint);
  t.dof = static_cast<int>(h.dof);
  t.has_config = h.has_config != 0;
  t.config = h.config;
  t.control_period = h.control_period;
  h.controller[sizeof h.controller - 1] = 0;
  t.controller = h.controller;
  f.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(f.tellg());
  if ((size - sizeof h) % sizeof(Record) != 0)
    throw InputError(path, 0, "", "a signal trace of whole 80-byte records (the file is cut short)");
  f.seekg(sizeof h);
  std::vector<Record> raw((size - sizeof h) / sizeof(Record));
  if (!raw.empty() &&
      !f.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(Record))))
    throw InputError(path, 0, "", "a readable signal trace");
  t.records.reserve(raw.size());
  for (const Record& r : raw) {
    SignalRecord s;
    s.signals.t = r.t;
    s.signals.q = r.q;
    s.signals.dq = r.dq;
    s.signals.tau_s = r.tau_s;
    s.signals.q_ref = r.q_ref;
    s.signals.dq_ref = r.dq_ref;
    s.signals.ddq_ref = r.ddq_ref;
    s.signals.u_prev = r.u_prev;
    s.u = r.u;
    s.status = static_cast<ControlStatus>(r.status);
    t.records.push_back(s);
  }
  return t;
}

void write_signal_trace(const SignalTrace& t, const std::string& path) {
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.joint = static_cast<std::uint32_t>(t.joint);
  h.dof = static_cast<std::uint32_t>(t.dof);
  h.has_config = t.has_config ? 1 : 0;
  h.control_period = t.control_period;
  h.config = t.config;
  std::strncpy(h.controller, t.controller.c_str(), sizeof h.controller - 1);
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  std::vector<Record> raw;
  raw.reserve(t.records.size());
  for (const SignalRecord& s : t.records)
    raw.push_back({s.signals.t, s.signals.q, s.signals.dq, s.signals.tau_s, s.signals.q_ref, s.signals.dq_ref,
                   s.signals.ddq_ref, s.signals.u_prev, s.u, static_cast<std::int32_t>(s.status), 0});
  bytes.append(reinterpret_cast<const char*>(raw.data()), raw.size() * sizeof(Record));
  core::write_file(path, bytes, core::WriteMode::truncate);  // not through a planted link
}

SignalRecorder::SignalRecorder(std::unique_ptr<ArmController> inner, long periods, double control_period,
                               const std::string& controller, std::vector<mrm_jc_config> configs)
    : inner_(std::move(inner)), capacity_(static_cast<std::size_t>(periods + 1)) {
  const int n = inner_->dof();
  u_prev_ = Eigen::VectorXd::Zero(n);
  traces_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    SignalTrace& t = traces_[static_cast<std::size_t>(i)];
    t.joint = i + 1;
    t.dof = n;
    t.controller = controller;
    t.control_period = control_period;
    t.has_config = !configs.empty();
    if (t.has_config) t.config = configs.at(static_cast<std::size_t>(i));
    t.records.reserve(capacity_);
  }
}

void SignalRecorder::reset(const ArmSignals& initial) noexcept {
  u_prev_.setZero();
  for (SignalTrace& t : traces_) t.records.clear();  // keeps the capacity
  inner_->reset(initial);
}

ControlStatus SignalRecorder::update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept {
  const ControlStatus status = inner_->update(in, dt, u);
  for (int i = 0; i < dof(); ++i) {
    SignalTrace& t = traces_[static_cast<std::size_t>(i)];
    if (t.records.size() < capacity_) {
      SignalRecord r;
      r.signals.t = in.t;
      r.signals.q = in.q[i];
      r.signals.dq = in.dq[i];
      r.signals.tau_s = in.tau_s[i];
      r.signals.q_ref = in.q_ref[i];
      r.signals.dq_ref = in.dq_ref[i];
      r.signals.ddq_ref = in.ddq_ref[i];
      r.signals.u_prev = u_prev_[i];
      r.u = u[i];
      r.status = status;
      t.records.push_back(r);  // within the reserved capacity: no allocation
    }
    u_prev_[i] = u[i];
  }
  return status;
}

void SignalRecorder::set_controller(const std::string& type, const std::vector<mrm_jc_config>& configs) {
  for (std::size_t i = 0; i < traces_.size(); ++i) {
    traces_[i].controller = type;
    traces_[i].has_config = !configs.empty();
    if (traces_[i].has_config) traces_[i].config = configs.at(i);
  }
}

std::vector<std::string> SignalRecorder::write(OutputTransaction& out, const std::string& prefix) const {
  std::vector<std::string> names;
  for (const SignalTrace& t : traces_) {
    const std::string name = fmt::format("{}joint_{}.bin", prefix, t.joint);
    write_signal_trace(t, out.temp_path(name));
    names.push_back(name);
  }
  return names;
}

}  // namespace mrm::pil
