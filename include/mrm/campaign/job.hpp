#pragma once
// What `mrm-ftc campaign FILE --out DIR` does, as one library call (the CLI, Python's
// mrm_ftc.campaign(..., out=DIR) and programs of one's own all run it): load and check the
// campaign file and every episode (bad input throws InputError before anything is written), open
// DIR's output transaction, run the episodes not yet finished (with resume: those the journal
// beside DIR does not hold), journal each as it finishes, write DIR/episodes.csv, summary.json,
// summary.md and DIR/figures/, and commit DIR as a whole (docs/campaigns.md).
#include <functional>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"

namespace mrm {

struct CampaignJob {
  std::string file;      // the campaign file
  std::string out_dir;   // DIR
  int workers = 0;       // threads of this process; 0: default_workers()
  bool resume = false;   // go on from the journal of an interrupted run into the same DIR
  bool figures = true;   // DIR/figures/ (scripts/plot_campaign.py)
  bool isolate = false;  // each plugin controller's run in a child process (CampaignSpec::isolate_plugins);
                         // one worker (workers 0 or 1; more is an InputError): fork needs one thread
  // mrm_ftc.campaign(..., controllers={name: Class}): bind_external_controllers (campaign_file.hpp).
  ExternalControllers external = {};
  SourceLocation external_where = {};  // where the classes were given (messages)
  int lanes = 1;                       // episodes per lockstep batch on this process's threads (CampaignOptions::lanes)
};

// Runs episodes somewhere else too (e.g. on MPI ranks): runs the episodes `todo` of the checked
// campaign (every episode has `dof` joints) with `workers` threads here, and calls done() with each
// finished episode's rows, one call at a time.
using EpisodeDistributor =
    std::function<void(const CampaignSpec& spec, int dof, int workers, const std::vector<long>& todo,
                       const std::function<void(std::vector<EpisodeRow>&&)>& done)>;

struct CampaignJobHooks {
  // During the pre-check (validate_campaign), one call at a time: episodes checked, in all.
  CheckProgress on_check;
  // After the checks, before the first episode: the episodes in all and those already finished.
  std::function<void(const CampaignSpec& spec, long episodes, long already)> on_start;
  // After each newly finished episode (journaled), one call at a time.
  std::function<void(const std::vector<EpisodeRow>& rows)> on_episode;
  // Empty: the episodes run on this process's threads (run_episodes).
  EpisodeDistributor distributor;
  // Empty: validate_campaign(spec, workers, on_check). Otherwise the pre-check in its place (e.g.
  // split across MPI ranks): returns the joint count, or throws the InputError of the lowest bad
  // episode, as validate_campaign does.
  std::function<int(const CampaignSpec& spec, int workers, const CheckProgress& progress)> validator;
};

struct CampaignJobResult {
  CampaignSpec spec;
  CampaignResult result;
  int workers = 0;               // threads used here
  long already = 0;              // episodes taken from the journal (resume)
  long diverged_runs = 0;        // rows with diverged set
  bool figures_written = false;  // false when asked for and the script could not make them
};

CampaignJobResult run_campaign_job(const CampaignJob& job, const CampaignJobHooks& hooks = {});

// The resume state of a campaign into `out_dir`: PARENT/.BASE.mrm-campaign (beside DIR, which is
// replaced whole at the end); its journal is STATE/journal. Removed once DIR is committed.
std::string campaign_state_dir(const std::string& out_dir);

}  // namespace mrm
