#pragma once
// Equal-budget tuning of controller gains (docs/tuning.md): per listed controller, the gains to
// tune with their bounds and scale, an objective over the training episodes drawn by campaign
// files, one pagmo2 algorithm, ONE budget of objective evaluations for every controller, a seed.
// Then, optionally, the held-out verdict: held-out campaigns (the same distributions, another
// seed) run with their own controllers plus each tuned one.
//
// Determinism: a candidate's objective depends on its gains and the training episodes alone
// (each (candidate, episode) run is independent, and the costs are summed in episode order once
// all are done), and pagmo's algorithms are seeded from the tuning seed: the outputs are the same
// bytes for any number of workers and lanes.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mrm/campaign/campaign.hpp"
#include "mrm/io/tuning_file.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// One episode's cost from its metrics (T = duration in s).
double episode_cost_single(const EpisodeMetrics& metrics, double duration, const TuningObjective& o);
std::array<double, 2> episode_cost_pareto(const EpisodeMetrics& metrics, double duration, const TuningObjective& o);

struct Evaluation {
  std::vector<double> gains;       // gains_of order
  std::vector<double> objectives;  // 1 (single) or 2 (pareto: total RMSE, total variation)
  long diverged = 0;               // training episodes that diverged
  bool invalid = false;            // the controller rejected these gains
};

struct ControllerTuning {
  std::vector<Evaluation> history;  // in evaluation order
  std::size_t best = 0;             // index into history: the least objective (pareto: of the
                                    // front's points, the least rmse + chattering_weight tv)
  std::vector<std::size_t> front;   // pareto: the final population's non-dominated points, by rmse
};

struct TuningResult {
  std::vector<ControllerTuning> controllers;  // TuningSpec::controllers order
};

// Runs the tuning of every controller in turn; `workers` threads evaluate each batch of
// candidates x training episodes, each thread up to `lanes` (candidate, episode) runs at once in
// lockstep (mrm/simulation/lockstep.hpp; 1: one at a time; at most kMaxLanes): the same result
// for any `workers` and `lanes`. on_progress(controller, evaluations done): with 0 as each
// controller starts, then after each batch.
TuningResult run_tuning(const TuningSpec& spec, int workers, int lanes,
                        const std::function<void(std::size_t, long)>& on_progress = {});

// For tests: off, CMA-ES runs as pagmo's one evolve() over all generations, one candidate a call
// (the reference the generation-at-a-time path must equal); on (the default), a generation's
// candidates are evaluated together (src/tuning/optimizer.cpp).
void cmaes_whole_generations_for_tests(bool on) noexcept;
// Since the process started: the CMA-ES generations whose candidates were evaluated together, and
// the candidates among them that the algorithm asked for but its scout had not named (run on
// their own, later: 0 unless pagmo's CMA-ES changes its order).
struct CmaesGenerationCounts {
  long together = 0;
  long answered_late = 0;
};
CmaesGenerationCounts cmaes_generation_counts_for_tests() noexcept;

// The held-out campaign of class k: its own controllers, then NAME_tuned per tuned controller.
CampaignSpec held_out_campaign(const TuningSpec& spec, const TuningResult& result, std::size_t k);

// Two objectives with `held_out_front: n`: the rows of controller c's front.csv (0-based) that run
// on the held-out campaigns: all of them when the front has at most n points, else n spread
// evenly along it by row (rounded), both ends included.
std::vector<std::size_t> held_out_front_rows(const TuningSpec& spec, const TuningResult& result, std::size_t c);
// The front's held-out campaign of class k: the held-out campaign's base, episodes and draws, run
// with NAME_fR (R: the 1-based row of NAME/front.csv) for every selected row of every controller,
// and nothing else (the campaign's own controllers are in held_out_campaign's run).
CampaignSpec held_out_front_campaign(const TuningSpec& spec, const TuningResult& result, std::size_t k);

// ---- output texts (deterministic functions of the spec and result) ----
// DIR/history.csv: controller,evaluation,objective[,objective2],<every tuned gain name>
std::string history_csv(const TuningSpec& spec, const TuningResult& result);
// DIR/<controller>/tuned.yaml: a `controller:` block a scenario can use as it is.
std::string tuned_yaml(const TuningSpec& spec, const TuningResult& result, std::size_t controller);
// DIR/<controller>/front.csv (pareto): rmse,total_variation,<gains> per front point.
std::string front_csv(const TuningSpec& spec, const TuningResult& result, std::size_t controller);
// DIR/tuning.json: the spec's essentials and each controller's best.
std::string tuning_json(const TuningSpec& spec, const TuningResult& result);

}  // namespace mrm
