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
#include "mrm/simulation/episode_metrics.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// ---- results ----

// Runs a loaded scenario without trajectory output and returns what it measured. A diverging run
// is a row with diverged set (and its cause).
EpisodeMetrics run_metrics(const Scenario& scenario);

// The same in a child process (fork; src/campaign/isolated_run.cpp): the child runs run_metrics
// and sends the packed row back through a pipe. When the child dies (a signal, e.g. a plugin's
// segmentation fault) or exits without a whole row, the row is diverged with the cause
// controller_crashed (diverged_at NaN, every joint metric NaN), and one line on stderr names the
// run (`what`, e.g. "episode 2, controller mine", episodes.csv's numbering) and the signal. Not for the real-time loop:
// it forks per run. An exception in the child is rethrown here (as std::runtime_error).
EpisodeMetrics run_metrics_isolated(const Scenario& scenario, const std::string& what);

struct EpisodeRow {
  long episode = 0;
  std::size_t controller = 0;  // index into CampaignSpec::controllers
  EpisodeMetrics metrics;      // episode_metrics.hpp (metric_columns(dof): episodes.csv's columns)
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

// The most episodes a lockstep batch takes (--lanes: 1 .. kMaxLanes; docs/performance.md,
// "Episodes in lockstep"). More is an error, never clamped.
inline constexpr int kMaxLanes = 256;

// run_episode of each of `episodes`, their plants stepped together: for each controller, the
// episodes' runs in lockstep batches of at most `lanes` (mrm/simulation/lockstep.hpp: those that
// can share a batch; the others, and plugins run in a child process, one at a time). Each row is
// bitwise run_episode's. The rows of each episode, in the order of `episodes`.
std::vector<std::vector<EpisodeRow>> run_episode_batch(const CampaignSpec& spec, const std::vector<long>& episodes,
                                                       int lanes);

// Whether the campaign's episodes may run in lockstep batches (run_episode_batch): not when a
// controller is a plugin or a Python class, which run one episode at a time.
bool campaign_batches(const CampaignSpec& spec);

// Runs the episodes handed out by next() (a thread-safe function returning the next episode
// index, or -1 when none are left) on `workers` threads; done() is called with each finished
// episode's rows, one call at a time. An exception stops the pool and is rethrown.
// With lanes > 1 each worker takes up to `lanes` episodes from next() at a time and runs them
// with run_episode_batch (the same rows); a campaign with a plugin or Python controller runs one
// episode at a time whatever `lanes` says (its journal then keeps every finished episode).
// With `total` > 0 (the number of episodes next() gives), the batches are those of
// lockstep_batch_at: `lanes` wide, the last round split evenly over the workers so that they end
// together; otherwise every batch takes up to `lanes`.
void run_episodes(const CampaignSpec& spec, int workers, const std::function<long()>& next,
                  const std::function<void(std::vector<EpisodeRow>&&)>& done, int lanes = 1, long total = 0);

struct CampaignOptions {
  int workers = 0;  // threads; 0 = default_workers() (core/parallel_for.hpp)
  // Episodes per lockstep batch (run_episodes; 1: one at a time), at most each worker's share
  // of the episodes to run.
  int lanes = 1;
  // Episodes already finished (e.g. read back from a journal): not run again, their rows kept.
  std::vector<EpisodeRow> finished;
  // Called with each newly finished episode's rows, one call at a time (journal, progress).
  std::function<void(const std::vector<EpisodeRow>&)> on_episode;
  bool validate = true;  // validate_campaign() first
};

// The episodes whose rows are not all in `finished`, in order: what a run (or a resumed one)
// still has to run.
std::vector<long> unfinished_episodes(const CampaignSpec& spec, const std::vector<EpisodeRow>& finished);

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
