#pragma once
// Run outputs: DIR/trajectory.csv and DIR/summary.json, both written atomically (to hidden
// temporary files in DIR, renamed into place only when the whole run has finished).
//
// trajectory.csv columns: t, then for each joint j = 1..n: q{j} (rad), dq{j} (rad/s),
// u{j} (commanded, motor side N m), tau{j} (applied, motor side N m), tau_s{j} (torque sensor,
// joint side N m), d{j} (disturbance, motor side N m), and with a reference q_ref{j}, dq_ref{j},
// e{j} = q - q_ref; then the controller's per-joint diagnostics (e.g. s{j}, omega_hat{j}) and,
// when it has an observer (omega_hat), upsilon{j} = -d/(I_m gamma), the disturbance part of
// the observer's target in rad/s^2 (paper Eq. 3).
#include <cstdio>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "mrm/simulator.hpp"

namespace mrm {

class CsvTrajectoryWriter final : public TrajectorySink {
 public:
  explicit CsvTrajectoryWriter(const std::string& path);  // opens (truncates) path; throws on failure
  ~CsvTrajectoryWriter() override;
  CsvTrajectoryWriter(const CsvTrajectoryWriter&) = delete;
  CsvTrajectoryWriter& operator=(const CsvTrajectoryWriter&) = delete;
  void begin(const Simulator& sim) override;
  void row(const Simulator& sim) override;
  void end(const Simulator& sim) override;
  bool ok() const noexcept { return ok_; }

 private:
  void put(double v);
  void flush_if_full();
  std::FILE* file_ = nullptr;
  std::string buffer_;         // reserved once; flushed when nearly full
  std::vector<std::string> diagnostic_names_;
  bool with_upsilon_ = false;
  bool ok_ = true;
};

std::string summary_json_text(const RunSummary& summary, const Simulator& sim);

// Files created inside DIR under temporary names; commit() renames them all into place, and a
// transaction destroyed without commit() removes them, leaving no partial output.
class OutputTransaction {
 public:
  explicit OutputTransaction(std::string dir);  // creates DIR if needed
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;
  // Temporary path for the final file DIR/name.
  std::string temp_path(const std::string& name);
  void write_text(const std::string& name, const std::string& text);
  void commit();

 private:
  std::string dir_;
  bool created_dir_ = false;
  std::vector<std::pair<std::string, std::string>> files_;  // (temp, final)
  bool committed_ = false;
};

}  // namespace mrm
