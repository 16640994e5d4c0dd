#include "mrm/output.hpp"

#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace mrm {

namespace {
constexpr std::size_t kBufferCapacity = 1 << 20;

bool has_name(const std::vector<std::string>& names, const char* name) {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}
}  // namespace

CsvTrajectoryWriter::CsvTrajectoryWriter(const std::string& path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write " + path);
  buffer_.reserve(kBufferCapacity);
}

CsvTrajectoryWriter::~CsvTrajectoryWriter() {
  if (file_) std::fclose(file_);
}

void CsvTrajectoryWriter::put(double v) {
  char tmp[32];
  const auto res = std::to_chars(tmp, tmp + sizeof tmp, v);  // shortest round-trip form
  buffer_.push_back(',');
  buffer_.append(tmp, res.ptr);
}

void CsvTrajectoryWriter::flush_if_full() {
  if (buffer_.size() + 64 * 1024 < kBufferCapacity) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) ok_ = false;
  buffer_.clear();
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
  buffer_ += h;
  buffer_ += '\n';
}

void CsvTrajectoryWriter::row(const Simulator& sim) {
  char tmp[32];
  const auto res = std::to_chars(tmp, tmp + sizeof tmp, sim.time());
  buffer_.append(tmp, res.ptr);
  const PlantState& x = sim.state();
  const Model& model = sim.plant_model().model;
  for (int i = 0; i < sim.dof(); ++i) {
    put(x.q[i]);
    put(x.dq[i]);
    put(sim.command()[i]);
    put(sim.applied_torque()[i]);
    put(sim.sensor_torque()[i]);
    put(sim.disturbance()[i]);
    if (sim.has_reference()) {
      put(sim.q_ref()[i]);
      put(sim.dq_ref()[i]);
      put(x.q[i] - sim.q_ref()[i]);
    }
    for (int k = 0; k < static_cast<int>(diagnostic_names_.size()); ++k) put(sim.controller().diagnostic(k, i));
    if (with_upsilon_) {
      const JointModule& m = model.modules[static_cast<std::size_t>(i)];
      put(-sim.disturbance()[i] / (m.rotor_inertia * m.gear_ratio));
    }
  }
  buffer_.push_back('\n');
  flush_if_full();
}

void CsvTrajectoryWriter::end(const Simulator&) {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) ok_ = false;
  buffer_.clear();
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

OutputTransaction::OutputTransaction(std::string dir) : dir_(std::move(dir)) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir_)) {
    fs::create_directories(dir_);
    created_dir_ = true;
  }
}

OutputTransaction::~OutputTransaction() {
  if (committed_) return;
  std::error_code ec;
  for (const auto& [tmp, final_path] : files_) std::filesystem::remove(tmp, ec);
  if (created_dir_ && std::filesystem::is_empty(dir_, ec)) std::filesystem::remove(dir_, ec);
}

std::string OutputTransaction::temp_path(const std::string& name) {
  const std::string tmp = dir_ + "/." + name + ".tmp." + std::to_string(::getpid());
  files_.emplace_back(tmp, dir_ + "/" + name);
  return tmp;
}

void OutputTransaction::write_text(const std::string& name, const std::string& text) {
  const std::string tmp = temp_path(name);
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + tmp);
}

void OutputTransaction::commit() {
  for (const auto& [tmp, final_path] : files_) std::filesystem::rename(tmp, final_path);
  committed_ = true;
}

}  // namespace mrm
