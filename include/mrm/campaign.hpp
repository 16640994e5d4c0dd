#pragma once
// Campaigns: many episodes of one base scenario, each with values drawn (`vary`) or swept
// (`grid`) at scenario key paths, each run once with every listed controller (paired: the same
// draws). See docs/campaigns.md for the file format and the statistics.
//
// Determinism: episode e's values depend on (seed, e) alone (SplitMix64 -> std::mt19937_64,
// whose output the C++ standard specifies, and this library's own transforms of its 64-bit
// integers; no std::*_distribution), and are passed to the scenario loader as shortest
// round-trip text. So the table is the same bytes for any number of threads or MPI ranks and
// after any interruption.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mrm/scenario.hpp"

namespace mrm {

// One `vary` or `grid` entry: a scenario key path and what it takes.
struct CampaignAxis {
  enum class Kind { uniform, log_uniform, normal, choice, grid };
  std::string path;                 // e.g. "faults[0].at", "robot.modules[2].link.mass"
  Kind kind = Kind::grid;
  double a = 0.0, b = 0.0;          // uniform/log_uniform: [a, b]; normal: mean a, standard deviation b
  double lo = 0.0, hi = 0.0;        // normal only: truncation bounds (-inf, +inf when not truncated)
  std::vector<std::string> values;  // choice / grid: each value as YAML text
  SourceLocation where;             // the campaign file, the entry's line, the path
};

// One `controllers` entry: a plain type (its default gains; the base's controller gains and
// options and any controller.* path of grid/vary apply), or a controller block (type, preset,
// gains, options) that replaces the base's `controller:` (a campaign with a block entry has no
// grid/vary path under controller.).
struct CampaignController {
  std::string name;     // the rows' `controller` column; unique in the campaign; default the type
  ControllerSpec spec;  // a plain type: spec.type only
  bool block = false;   // spec is a whole controller block
  SourceLocation where;
};

struct CampaignSpec {
  std::string file;                      // the campaign file
  std::string base;                      // the base scenario file (resolved against the campaign file)
  std::vector<CampaignController> controllers;  // in the file's order
  SourceLocation controllers_where;
  long episodes_per_point = 1;           // `episodes`: draws per grid point
  std::uint64_t seed = 0;
  std::vector<CampaignAxis> grid;        // file order; the last one varies fastest
  std::vector<CampaignAxis> vary;        // file order
  // A hash of the bytes of the campaign file, the base scenario and its robot file: a journal
  // written for other bytes is refused on resume.
  std::uint64_t fingerprint = 0;

  long grid_points() const;
  long episode_count() const { return grid_points() * episodes_per_point; }
  // The grid paths then the vary paths: the parameter columns of episodes.csv.
  std::vector<std::string> parameter_columns() const;
  std::vector<std::string> controller_names() const;
};

// Parses and checks a campaign file (strict: unknown keys, types, ranges; InputError
// FILE:LINE: KEY: EXPECTED). Does not load the scenario (see validate_campaign).
CampaignSpec load_campaign_file(const std::string& path);

// Episode e's parameter values as YAML/CSV text, in parameter_columns() order. Pure function of
// (spec, e).
std::vector<std::string> episode_values(const CampaignSpec& spec, long episode);

// The episode's scenario for the spec's controller number `controller`, loaded and checked
// (throws InputError at the campaign file's line and path on a draw the scenario cannot take).
Scenario episode_scenario(const CampaignSpec& spec, long episode, std::size_t controller);

// ---- results ----

// Runs a loaded scenario without trajectory output (output.every is set to 1 for the metrics) and
// returns its row of metrics (metric_columns order). A diverging run is a row with diverged = 1.
std::vector<double> run_metrics(Scenario scenario);

// The metric columns of one row, in order (per joint j = 1..dof unless noted):
//   rmse{j}, max_abs_e{j} (rad), max_abs_tau{j} (N m, applied, motor side),
//   saturated_fraction{j}, u_total_variation{j} (N m, motor side), rmse_after_fault{j} (rad,
//   over the control instants t >= the earliest fault's onset; NaN without faults),
//   rmse_total (rad, root-sum-square of rmse{j}), diverged (0/1), diverged_at_s (s; NaN if not).
std::vector<std::string> metric_columns(int dof);

struct EpisodeRow {
  long episode = 0;
  std::size_t controller = 0;   // index into CampaignSpec::controllers
  std::vector<double> metrics;  // metric_columns(dof) order
};

struct CampaignResult {
  std::vector<std::string> controllers;
  std::vector<std::string> parameter_columns;
  int dof = 0;
  long episodes = 0;
  std::vector<EpisodeRow> rows;  // sorted by episode, then controller
};

// Runs one episode with every controller (no trajectory output). A diverging run is a row with
// diverged = 1. Throws InputError only for a scenario that episode_scenario rejects.
std::vector<EpisodeRow> run_episode(const CampaignSpec& spec, long episode);

// Loads every episode's scenario with every controller and builds its simulator (then drops
// it), on `workers` threads; throws the InputError of the lowest failing episode. Nothing runs.
// Returns the robot's joint count (the same in every episode, or an InputError).
int validate_campaign(const CampaignSpec& spec, int workers);

// Runs the episodes handed out by next() (a thread-safe function returning the next episode
// index, or -1 when none are left) on `workers` threads; done() is called with each finished
// episode's rows, one call at a time. An exception stops the pool and is rethrown.
void run_episodes(const CampaignSpec& spec, int workers, const std::function<long()>& next,
                  const std::function<void(std::vector<EpisodeRow>&&)>& done);

struct CampaignOptions {
  int workers = 0;  // threads; 0 = std::thread::hardware_concurrency()
  // Episodes already finished (e.g. read back from a journal): not run again, their rows kept.
  std::vector<EpisodeRow> finished;
  // Called with each newly finished episode's rows, one call at a time (journal, progress).
  std::function<void(const std::vector<EpisodeRow>&)> on_episode;
  bool validate = true;  // validate_campaign() first
};

// validate_campaign (unless told not to), then runs every episode not in options.finished and
// returns the whole table.
CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& options);

// The table's header for (spec, dof), and the result assembled from rows in any order
// (sorted; every (episode, controller) must be present exactly once).
CampaignResult assemble_result(const CampaignSpec& spec, int dof, std::vector<EpisodeRow> rows);

// ---- output texts (deterministic functions of the result) ----
std::string episodes_csv(const CampaignSpec& spec, const CampaignResult& result);
std::string summary_json(const CampaignSpec& spec, const CampaignResult& result);
std::string summary_md(const CampaignSpec& spec, const CampaignResult& result);

}  // namespace mrm
