#pragma once
// The fault-tolerance benchmark (docs/benchmark.md): `mrm-ftc benchmark --controller SPEC
// [--suite NAME] --out DIR` as library calls. run_benchmark runs a submitted controller on every
// entry of a suite (a fault class on an arm: a campaign) on the same draws as the suite's committed
// reference rows (the shipped controllers, default and tuned gains), compares them paired and
// writes the scorecard (DIR/scorecard.md, scorecard.json, episodes/CLASS_ARM.csv, figures/).
// write_benchmark_reference runs the shipped controllers and writes those reference rows
// (scripts/benchmark_reference.sh). The CLI (app/commands/benchmark.cpp) and the Python module call
// these. Bad input (an unknown suite, a controller that does not build, stale reference rows)
// throws InputError before anything is written.
#include <functional>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"
#include "mrm/io/benchmark_file.hpp"

namespace mrm {

// The controller a benchmark judges.
struct SubmittedController {
  std::string name;         // its rows' controller column (made unique against the reference names)
  std::string description;  // what it is, for the scorecard ("built-in type pd_jtf", "plugin /x/libmine.so")
  // Its controller block on an arm (the entry's base scenario: its joints and constants).
  std::function<ControllerSpec(const Scenario& base)> spec_for;
};

// The command line's --controller SPEC: a built-in type (controller_types(), but open_loop and
// plugin), a plugin library (a path ending in .so: type plugin, its schema's default gains), or a
// controller file (a path ending in .yaml, .yml or .json holding a `controller:` block,
// load_controller_file). Anything else, or a file that does not exist, is an InputError at
// "command line: --controller".
SubmittedController submitted_controller(const std::string& spec);

struct BenchmarkJob {
  std::string suite = "standard";  // a suite name or a suite file (benchmark_suite_file)
  std::string out_dir;             // DIR, replaced as a whole (OutputTransaction)
  int workers = 0;                 // threads; 0: default_workers()
  bool figures = true;             // DIR/figures/ (scripts/plot_benchmark.py)
  int lanes = 1;                   // episodes per lockstep batch on each thread (CampaignOptions::lanes)
};

struct BenchmarkHooks {
  // Before each entry runs: the entry and its runs (episodes x controllers).
  std::function<void(const BenchmarkEntry& entry, long runs)> on_entry;
};

struct BenchmarkJobResult {
  BenchmarkSuite suite;
  std::string submitted;  // the submitted controller's name ("" for the reference)
  int workers = 0;
  int lanes = 1;
  long runs = 0, diverged_runs = 0;  // the runs made here (the reference rows read are not counted)
  bool figures_written = false;
};

BenchmarkJobResult run_benchmark(const BenchmarkJob& job, const SubmittedController& submitted,
                                 const BenchmarkHooks& hooks = {});

// Runs every entry of the suite with its campaign's controllers (default gains) and its tuned
// ones (NAME_tuned) and writes DIR/CLASS_ARM.csv (reference_rows_csv) and DIR/reference.json (the
// provenance: version, every controller's resolved gains, the inputs' digests).
BenchmarkJobResult write_benchmark_reference(const BenchmarkJob& job, const BenchmarkHooks& hooks = {});

// The reference rows file of a result: episodes.csv's bytes (episodes_csv), whose last column
// `diverged_cause` (the cause's word, empty when not diverged) tells input failures apart.
std::string reference_rows_csv(const CampaignSpec& spec, const CampaignResult& result);

// The reference rows of an entry read back: every controller's rows in episode order. Checked
// against the entry's campaign: the header, every episode's drawn values (episode_values) and the
// count; anything else is an InputError at the file and line.
struct ReferenceRows {
  std::vector<std::string> controllers;
  std::vector<std::vector<EpisodeMetrics>> rows;  // [controller][episode]
};
ReferenceRows read_reference_rows(const std::string& file, const CampaignSpec& spec, int dof);

// The scorecard's measures of an episode, each over the joints (docs/benchmark.md, "The
// scorecard"): rmse_total, rmse_after_fault (root-sum-square), peak_e_after_fault (max),
// recovery_time_s (max: the arm has recovered when its last joint has; +inf never), control_effort
// (sum), saturated_fraction (mean), u_total_variation (sum).
struct BenchmarkMeasure {
  const char* name;
  const char* unit;
  const char* definition;
  double (*get)(const EpisodeMetrics& m);
};
const std::vector<BenchmarkMeasure>& benchmark_measures();

}  // namespace mrm
