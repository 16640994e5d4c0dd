#pragma once
// What `mrm-ftc tune FILE --out DIR` does, as one library call (the CLI, Python's mrm_ftc.tune
// and programs of one's own all run it): load and check the tuning file (bad input throws
// InputError before anything runs or is written), open DIR's output transaction, tune every
// controller with the same budget, write DIR/history.csv, tuning.json and per controller
// tuned.yaml (and front.csv for the two-objective form), run the held-out campaigns into
// DIR/held_out/CLASS/ (and the fronts' points into DIR/held_out_front/CLASS/), draw the figures, and commit DIR as a
// whole (docs/tuning.md).
#include <functional>
#include <string>

#include "mrm/campaign/campaign.hpp"
#include "mrm/tuning/tuning.hpp"

namespace mrm {

struct TuningJob {
  std::string file;     // the tuning file
  std::string out_dir;  // DIR
  int workers = 0;      // threads; 0: default_workers()
  bool figures = true;  // DIR/figures/ and held_out/CLASS/figures/
  // mrm_ftc.tune(..., controllers={name: Class}): the classes the file's type: python entries name.
  ExternalControllers external = {};
  int lanes = 1;  // runs per lockstep batch on each thread (run_tuning; the held-out CampaignOptions::lanes)
};

struct TuningJobHooks {
  // After the checks, before the tuning: the spec and the threads that will run it.
  std::function<void(const TuningSpec& spec, int workers)> on_start;
  // run_tuning's progress: (controller, evaluations done), with 0 as each controller starts.
  std::function<void(std::size_t controller, long done)> on_progress;
  // After the tuning's outputs are written (into the transaction), before the held-out campaigns.
  std::function<void(const TuningSpec& spec, const TuningResult& result)> on_tuned;
  // After held-out class k ran (its campaign and result).
  std::function<void(std::size_t k, const CampaignSpec& campaign, const CampaignResult& result)> on_held_out;
  // Two objectives with held_out_front: after the front's held-out campaign of class k ran.
  std::function<void(std::size_t k, const CampaignSpec& campaign, const CampaignResult& result)> on_held_out_front;
};

struct TuningJobResult {
  TuningSpec spec;
  TuningResult result;
  int workers = 0;
  bool figures_written = false;  // false when asked for and a figure script failed
};

TuningJobResult run_tuning_job(const TuningJob& job, const TuningJobHooks& hooks = {});

}  // namespace mrm
