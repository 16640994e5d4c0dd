#include "mrm/output/run_output.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "mrm/core/no_follow.hpp"
#include "mrm/output/provenance.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm {

namespace {
constexpr std::size_t kBufferCapacity = 1 << 20;
}  // namespace

CsvTrajectoryWriter::CsvTrajectoryWriter(const std::string& path, Formatting formatting) : formatting_(formatting) {
  file_ = core::fopen_for_writing(path, core::WriteMode::truncate);  // not through a planted link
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
  columns_def_ = TrajectoryColumns(sim);
  columns_ = columns_def_.size();
  for (std::size_t c = 0; c < columns_; ++c) {
    if (c > 0) text_ += ',';
    text_ += columns_def_.names()[c];
  }
  text_ += '\n';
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
  columns_def_.fill(sim, filling_.data() + filling_rows_ * columns_);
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
  stop_formatter();                    // formats a block still pending, then returns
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
  if (s.diverged) j["diverged_reason"] = s.diverged_reason();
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
    // The benchmark's measures (docs/benchmark.md): null without a fault (or a reference) in the
    // run; recovery_time_s "never" when |e| is above the threshold at the run's last instant.
    const auto number_or_null = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    o["rmse_after_fault_rad"] = s.has_reference ? number_or_null(js.rmse_after_fault) : nlohmann::json(nullptr);
    o["peak_error_after_fault_rad"] =
        s.has_reference ? number_or_null(js.peak_error_after_fault) : nlohmann::json(nullptr);
    o["recovery_time_s"] = !s.has_reference || std::isnan(js.recovery_time) ? nlohmann::json(nullptr)
                           : std::isinf(js.recovery_time)                   ? nlohmann::json("never")
                                                                            : nlohmann::json(js.recovery_time);
    o["control_effort_N2m2s"] = js.control_effort;
    joints.push_back(o);
  }
  j["joints"] = joints;
  j["units"] = {{"torques", "motor side, N m"},
                {"errors", "rad, e = q - q_ref, every control instant"},
                {"control_effort", "N^2 m^2 s, motor side: the integral of u^2"},
                {"recovery_threshold_rad", kRecoveryThreshold}};
  nlohmann::json p = provenance::program<nlohmann::json>();
  p["sources"] = provenance::sources<nlohmann::json>(sim.scenario().sources);
  p["controller"] = provenance::controller<nlohmann::json>(resolved_controller(sim.scenario()));
  p["robot"] = provenance::robot<nlohmann::json>(sim.scenario().model);
  if (sim.scenario().plant_engine)
    p["robot_note"] = "links, inertias and gravity are the MJCF's (sources); modules hold the mapping's motors";
  j["provenance"] = std::move(p);
  return j.dump(2) + "\n";
}

namespace {
// Two sinks fed the same rows.
class TeeSink final : public TrajectorySink {
 public:
  TeeSink(TrajectorySink& a, TrajectorySink& b) : a_(a), b_(b) {}
  void begin(const Simulator& sim) override {
    a_.begin(sim);
    b_.begin(sim);
  }
  void row(const Simulator& sim) override {
    a_.row(sim);
    b_.row(sim);
  }
  void end(const Simulator& sim) override {
    a_.end(sim);
    b_.end(sim);
  }

 private:
  TrajectorySink& a_;
  TrajectorySink& b_;
};
}  // namespace

RunSummary write_run(Simulator& sim, OutputTransaction& out, const std::string& prefix, TrajectorySink* also) {
  const std::string trajectory = prefix + "trajectory.csv";
  RunSummary summary;
  {
    const std::string path = out.temp_path(trajectory);
    std::unique_ptr<CsvTrajectoryWriter> writer;
    try {
      writer = std::make_unique<CsvTrajectoryWriter>(path);
    } catch (const std::runtime_error&) {
      throw std::runtime_error("cannot write " + out.dir() + "/" + trajectory + ": " + std::strerror(errno));
    }
    if (also) {
      TeeSink tee(*writer, *also);
      summary = sim.run(&tee);
    } else {
      summary = sim.run(writer.get());
    }
    if (!writer->ok()) throw std::runtime_error("could not write " + out.dir() + "/" + trajectory);
  }
  out.write_text(prefix + "summary.json", summary_json_text(summary, sim));
  return summary;
}

}  // namespace mrm
