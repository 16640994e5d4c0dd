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

#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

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
