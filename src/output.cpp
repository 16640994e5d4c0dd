#include "mrm/output.hpp"

#include <charconv>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

namespace mrm {

namespace {
constexpr std::size_t kBufferCapacity = 1 << 20;

bool has_name(const std::vector<std::string>& names, const char* name) {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}
}  // namespace

CsvTrajectoryWriter::CsvTrajectoryWriter(const std::string& path, Formatting formatting) : formatting_(formatting) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write " + path);
  text_.reserve(kBufferCapacity);
}

CsvTrajectoryWriter::~CsvTrajectoryWriter() {
  stop_formatter();
  if (file_) std::fclose(file_);
}

void CsvTrajectoryWriter::stop_formatter() noexcept {
  if (!formatter_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  formatter_.join();
}

void CsvTrajectoryWriter::begin(const Simulator& sim) {
  diagnostic_names_ = sim.controller().diagnostic_names();
  with_upsilon_ = has_name(diagnostic_names_, "omega_hat");
  std::string h = "t";
  for (int j = 1; j <= sim.dof(); ++j) {
    const std::string s = std::to_string(j);
    for (const char* c : {"q", "dq", "u", "tau", "tau_s", "d"}) h += std::string(",") + c + s;
    if (sim.has_reference())
      for (const char* c : {"q_ref", "dq_ref", "e"}) h += std::string(",") + c + s;
    for (const auto& name : diagnostic_names_) h += "," + name + s;
    if (with_upsilon_) h += ",upsilon" + s;
  }
  text_ += h;
  text_ += '\n';
  const std::size_t per_joint = 6 + (sim.has_reference() ? 3 : 0) + diagnostic_names_.size() + (with_upsilon_ ? 1 : 0);
  columns_ = 1 + per_joint * static_cast<std::size_t>(sim.dof());
  filling_.assign(kRowsPerBlock * columns_, 0.0);
  pending_.assign(kRowsPerBlock * columns_, 0.0);
  filling_rows_ = pending_rows_ = 0;
  pending_full_ = closing_ = false;
  if (formatting_ == Formatting::in_loop) return;
  try {
    formatter_ = std::thread([this] { formatter_loop(); });
  } catch (const std::system_error&) {
    // No thread: hand_over() formats in the loop instead.
  }
}

void CsvTrajectoryWriter::row(const Simulator& sim) {
  double* v = filling_.data() + filling_rows_ * columns_;
  *v++ = sim.time();
  const PlantState& x = sim.state();
  const Model& model = sim.plant_model().model;
  const int diagnostics = static_cast<int>(diagnostic_names_.size());
  for (int i = 0; i < sim.dof(); ++i) {
    *v++ = x.q[i];
    *v++ = x.dq[i];
    *v++ = sim.command()[i];
    *v++ = sim.applied_torque()[i];
    *v++ = sim.sensor_torque()[i];
    *v++ = sim.disturbance()[i];
    if (sim.has_reference()) {
      *v++ = sim.q_ref()[i];
      *v++ = sim.dq_ref()[i];
      *v++ = x.q[i] - sim.q_ref()[i];
    }
    for (int k = 0; k < diagnostics; ++k) *v++ = sim.controller().diagnostic(k, i);
    if (with_upsilon_) {
      const JointModule& m = model.modules[static_cast<std::size_t>(i)];
      *v++ = -sim.disturbance()[i] / (m.rotor_inertia * m.gear_ratio);
    }
  }
  if (++filling_rows_ == kRowsPerBlock) hand_over();
}

void CsvTrajectoryWriter::hand_over() {
  if (!formatter_.joinable()) {
    format_rows(filling_.data(), filling_rows_);
    filling_rows_ = 0;
    return;
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !pending_full_; });
    filling_.swap(pending_);  // swaps the buffers' pointers: no allocation
    pending_rows_ = filling_rows_;
    pending_full_ = true;
  }
  changed_.notify_all();
  filling_rows_ = 0;
}

void CsvTrajectoryWriter::formatter_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return pending_full_ || closing_; });
    if (pending_full_) {  // a block handed over before closing is still formatted
      lock.unlock();
      format_rows(pending_.data(), pending_rows_);
      lock.lock();
      pending_full_ = false;
      changed_.notify_all();
      continue;
    }
    return;
  }
}

void CsvTrajectoryWriter::format_rows(const double* values, std::size_t rows) {
  char tmp[32];
  for (std::size_t r = 0; r < rows; ++r) {
    const double* v = values + r * columns_;
    for (std::size_t c = 0; c < columns_; ++c) {
      if (c > 0) text_.push_back(',');
      const auto res = std::to_chars(tmp, tmp + sizeof tmp, v[c]);  // shortest round-trip form
      text_.append(tmp, res.ptr);
    }
    text_.push_back('\n');
    if (text_.size() + 64 * 1024 >= kBufferCapacity) write_text();
  }
}

void CsvTrajectoryWriter::write_text() {
  if (!text_.empty() && std::fwrite(text_.data(), 1, text_.size(), file_) != text_.size()) ok_ = false;
  text_.clear();
}

void CsvTrajectoryWriter::end(const Simulator&) {
  if (filling_rows_ > 0) hand_over();  // formats in the loop when there is no formatter thread
  stop_formatter();                     // formats a block still pending, then returns
  write_text();
  if (std::fflush(file_) != 0) ok_ = false;
}

std::string summary_json_text(const RunSummary& s, const Simulator& sim) {
  nlohmann::json j;
  j["scenario"] = sim.scenario().file;
  j["robot"] = sim.plant_model().model.name;
  j["controller"] = sim.scenario().controller.type;
  j["decentralized"] = sim.controller().decentralized();
  j["steps"] = s.steps;
  j["duration_s"] = s.duration;
  j["control_period_s"] = sim.scenario().simulation.control_period;
  j["diverged"] = s.diverged;
  j["diverged_at_s"] = s.diverged ? nlohmann::json(s.diverged_at) : nlohmann::json(nullptr);
  if (s.diverged) j["diverged_reason"] = s.diverged_reason;
  j["wall_time_s"] = s.wall_time_s;
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const JointStats& js = s.joints[i];
    nlohmann::json o;
    o["joint"] = i + 1;
    if (s.has_reference) {
      o["rmse_rad"] = js.rmse;
      o["max_abs_error_rad"] = js.max_abs_error;
    } else {
      o["rmse_rad"] = nullptr;
      o["max_abs_error_rad"] = nullptr;
    }
    o["max_abs_tau_Nm"] = js.max_abs_tau;
    o["saturated_fraction"] = js.saturated_fraction;
    o["u_total_variation_Nm"] = js.u_total_variation;
    joints.push_back(o);
  }
  j["joints"] = joints;
  j["units"] = {{"torques", "motor side, N m"}, {"errors", "rad, e = q - q_ref, every control instant"}};
  return j.dump(2) + "\n";
}

}  // namespace mrm
