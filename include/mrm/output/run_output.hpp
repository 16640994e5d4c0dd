#pragma once
// Run outputs: DIR/trajectory.csv and DIR/summary.json, written through an OutputTransaction
// (output_transaction.hpp): DIR shows both files of one run or neither.
//
// trajectory.csv columns: see trajectory_columns.hpp (one definition for every sink).
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <thread>
#include <vector>

#include "mrm/output/output_transaction.hpp"
#include "mrm/simulation/simulator.hpp"
#include "mrm/simulation/trajectory_columns.hpp"

namespace mrm {

// Rows are captured as numbers in the simulate loop and formatted (shortest round-trip text,
// std::to_chars) and written by a formatter thread, off the loop: the loop hands over a block
// of kRowsPerBlock rows and goes on filling a second one (it waits only if the formatter is
// still busy with the previous block). Without a thread (std::thread failed to start) the
// same text is formatted in the loop. Buffers are sized in begin(): no allocation per row.
class CsvTrajectoryWriter final : public TrajectorySink {
 public:
  // background: a formatter thread (falls back to in_loop if it cannot start); in_loop: no
  // thread, for environments that want none. Both write the same bytes.
  enum class Formatting { background, in_loop };
  // Opens (truncates) path; throws on failure.
  explicit CsvTrajectoryWriter(const std::string& path, Formatting formatting = Formatting::background);
  ~CsvTrajectoryWriter() override;
  CsvTrajectoryWriter(const CsvTrajectoryWriter&) = delete;
  CsvTrajectoryWriter& operator=(const CsvTrajectoryWriter&) = delete;
  void begin(const Simulator& sim) override;
  void row(const Simulator& sim) override;
  void end(const Simulator& sim) override;  // formats and writes what is left; joins the formatter
  // False once a write failed. Final after end().
  bool ok() const noexcept { return ok_.load(); }

  static constexpr std::size_t kRowsPerBlock = 256;

 private:
  void hand_over();                                          // loop side
  void format_rows(const double* values, std::size_t rows);  // formatter side
  void write_text();
  void formatter_loop();
  void stop_formatter() noexcept;

  std::FILE* file_ = nullptr;
  Formatting formatting_;
  TrajectoryColumns columns_def_;
  std::size_t columns_ = 0;
  std::vector<double> filling_, pending_;  // kRowsPerBlock x columns_ each
  std::size_t filling_rows_ = 0, pending_rows_ = 0;
  std::string text_;  // formatted text not yet written (formatter side)
  std::thread formatter_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool pending_full_ = false;  // guarded by mutex_
  bool closing_ = false;       // guarded by mutex_
  std::atomic<bool> ok_{true};
};

// summary.json: the run's metrics (keys and units in the text: per joint rmse_rad,
// max_abs_error_rad, max_abs_tau_Nm (applied, motor side), saturated_fraction,
// u_total_variation_Nm, and the benchmark's measures rmse_after_fault_rad,
// peak_error_after_fault_rad, recovery_time_s (null without a fault, "never" when not recovered
// by the run's end) and control_effort_N2m2s (motor side)), then its provenance block
// (mrm/output/provenance.hpp: version, revision, the files read, the controller as resolved).
std::string summary_json_text(const RunSummary& summary, const Simulator& sim);

// Runs `sim` and writes PREFIX/trajectory.csv and PREFIX/summary.json into the transaction
// (prefix "" or ending in '/'); `simulate` and studies write their runs here. Messages name
// out.dir(), not the staging directory. Throws std::runtime_error when a file cannot be written.
// `also` (may be null) receives the same rows as the trajectory file.
RunSummary write_run(Simulator& sim, OutputTransaction& out, const std::string& prefix = "",
                     TrajectorySink* also = nullptr);

}  // namespace mrm
