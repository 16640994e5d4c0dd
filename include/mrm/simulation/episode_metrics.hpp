#pragma once
// What one run (an episode) measured: per joint and for the whole run, computed once by the
// simulator's record stage (simulator.hpp) and read by everything that reports, compares or
// optimises runs: simulate's summary.json, study tables, campaign rows, the tuning objective, the
// MPI messages, the journal and the Python module.
//
// The metric table (metric_table()) is the one list of what a row holds, in episodes.csv's column
// order: its names, units and accessors. Rows of numbers (metric_row) are only for files and
// messages; code reads the struct's fields.
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace mrm {

// Why a run stopped early. Numbered for the journal and the MPI messages (append only).
enum class DivergenceCause : int {
  none = 0,
  controller_non_finite = 1,  // the controller produced a non-finite command
  plant_non_finite = 2,       // the integrator met a non-finite state or torque
  plant_singular = 3,         // the dynamics could not be solved
  speed_limit = 4,            // |dq| beyond simulation.max_speed, or a non-finite position
  controller_failed = 5,      // the controller gave no command (ControlStatus::failed: e.g. an
                              // emulated joint module that stopped answering; its owner says why)
  plant_engine_warning = 6,   // the plant's engine (MuJoCo) warned: e.g. mjWARN_BADQACC, a full contact buffer
  // The scenario's inputs, not the controller or the plant: the run stops at the first instant
  // that needs the non-finite value, and diverged_at is the input's own time (a reference's
  // finite-difference sample lies up to 4 x 0.01 s ahead of the instant). Campaign statistics
  // keep these episodes apart from the controllers' divergences (docs/campaigns.md).
  reference_non_finite = 7,    // a reference expression (q, dq or ddq) gave NaN or inf
  disturbance_non_finite = 8,  // a disturbance expression gave NaN or inf
  // The episode ran isolated in a child process (campaign --isolate) and the process died (a
  // signal, e.g. a plugin's segmentation fault) or exited without its row; diverged_at is NaN.
  controller_crashed = 9,
};
inline constexpr int kDivergenceCauseCount = 10;

// Whether a run stopped because of a scenario input (reference, disturbance) rather than the
// controller or the plant.
constexpr bool is_input_failure(DivergenceCause cause) noexcept {
  return cause == DivergenceCause::reference_non_finite || cause == DivergenceCause::disturbance_non_finite;
}

// The message for a cause (summary.json's diverged_reason, the CLI's line), e.g.
// "the controller produced a non-finite command"; "" for none.
const char* to_string(DivergenceCause cause) noexcept;
// The cause as a word, e.g. "controller_non_finite".
const char* divergence_cause_name(DivergenceCause cause) noexcept;

struct JointStats {
  double rmse = 0.0;                // rad, over every control instant (needs a reference)
  double max_abs_error = 0.0;       // rad
  double max_abs_tau = 0.0;         // N m, applied, motor side
  double saturated_fraction = 0.0;  // fraction of control instants with the command beyond the true limits
  double u_total_variation = 0.0;   // N m, motor side: sum |u_k - u_{k-1}| (a chattering index)
  // rad, over the control instants at or after the earliest fault's onset; NaN without faults
  // (or when the run ended before the onset).
  double rmse_after_fault = std::numeric_limits<double>::quiet_NaN();
  // The benchmark's measures (docs/benchmark.md, "Measures"):
  // rad: max |e| over the control instants at or after the earliest fault's onset (NaN as above).
  double peak_error_after_fault = std::numeric_limits<double>::quiet_NaN();
  // s: recovery_time() with kRecoveryThreshold: +inf ("never") when |e| is above the threshold at
  // the run's last instant; NaN as above.
  double recovery_time = std::numeric_limits<double>::quiet_NaN();
  // N^2 m^2 s, motor side: the integral of u^2 over the run (control_effort_step()).
  double control_effort = 0.0;
};

// The recovery threshold the benchmark states: |e| <= 0.01 rad (0.57 degrees).
inline constexpr double kRecoveryThreshold = 0.01;

// Recovery time, from the onset t_f until |e| stays at or below the threshold: fed the control
// instants in order, it is t_r - t_f with t_r the first instant at or after t_f from which on every
// instant has |e| <= threshold; +inf when the last instant fed has |e| > threshold ("never"); NaN
// when no instant was at or after t_f. Allocation-free (the simulator's record stage runs it).
class RecoveryClock {
 public:
  RecoveryClock() = default;
  RecoveryClock(double onset, double threshold) noexcept : onset_(onset), threshold_(threshold) {}
  void add(double t, double abs_e) noexcept {
    if (!(t >= onset_)) return;
    seen_ = true;
    if (!(abs_e <= threshold_))
      recovered_at_ = std::numeric_limits<double>::quiet_NaN();
    else if (std::isnan(recovered_at_))
      recovered_at_ = t;
  }
  double result() const noexcept {
    if (!seen_) return std::numeric_limits<double>::quiet_NaN();
    return std::isnan(recovered_at_) ? std::numeric_limits<double>::infinity() : recovered_at_ - onset_;
  }

 private:
  double onset_ = std::numeric_limits<double>::infinity();
  double threshold_ = kRecoveryThreshold;
  double recovered_at_ = std::numeric_limits<double>::quiet_NaN();
  bool seen_ = false;
};

// The same over a whole signal: instants t[k] (increasing) with errors e[k].
double recovery_time(const std::vector<double>& t, const std::vector<double>& e, double onset, double threshold);

// One control period's share of the control effort E = integral of u(t)^2 dt: the command u is held
// over the period dt (zero-order hold), so the integral is exactly the sum of u_k^2 dt.
inline double control_effort_step(double u, double dt) noexcept { return u * u * dt; }

// CVaR at level alpha (e.g. 0.9) of a sample: the mean of its largest ceil((1 - alpha) n) values
// (at least one); NaN for an empty sample. The values are sorted ascending.
double cvar_sorted(const std::vector<double>& sorted, double alpha);

struct EpisodeMetrics {
  std::vector<JointStats> joints;  // one per joint
  double rmse_total = 0.0;         // rad: root-sum-square of the joints' rmse
  bool diverged = false;
  double diverged_at = std::numeric_limits<double>::quiet_NaN();  // s
  DivergenceCause diverged_cause = DivergenceCause::none;

  int dof() const noexcept { return static_cast<int>(joints.size()); }
  // N m, motor side: the joints' u_total_variation summed in joint order (the smoothness the
  // campaign pairs compare and the tuning objective charges).
  double u_total_variation() const noexcept {
    double v = 0.0;
    for (const JointStats& js : joints) v += js.u_total_variation;
    return v;
  }
};

// One column of the metric table: per_joint columns appear once per joint (NAME1 ... NAMEn, the
// joints' blocks first, in joint order), then the episode's columns.
struct MetricColumn {
  const char* name;  // episodes.csv's column (with the joint's number appended when per_joint)
  const char* unit;  // "rad", "N m" (motor side), "s", "" (a fraction, a flag)
  bool per_joint;
  double (*get)(const EpisodeMetrics& m, int joint);
  void (*set)(EpisodeMetrics& m, int joint, double value);
};

// rmse, max_abs_e, max_abs_tau, saturated_fraction, u_total_variation, rmse_after_fault,
// peak_e_after_fault, recovery_time_s, control_effort (per joint); rmse_total, diverged (0/1),
// diverged_at_s.
const std::array<MetricColumn, 12>& metric_table() noexcept;

// The column names of a row for dof joints (episodes.csv's metric columns), in row order.
std::vector<std::string> metric_columns(int dof);
// The metrics as a row of numbers in metric_columns(dof) order, and one of them by its index.
std::vector<double> metric_row(const EpisodeMetrics& m);
double metric_value(const EpisodeMetrics& m, std::size_t column);

// A row's packed form for the journal and MPI: metric_row, then the cause's number.
std::size_t packed_metric_size(int dof) noexcept;
void pack_metrics(const EpisodeMetrics& m, double* out) noexcept;
// False when `in` is not such a row (a cause number out of range, a non-0/1 diverged flag).
bool unpack_metrics(const double* in, int dof, EpisodeMetrics& m);

}  // namespace mrm
