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
// bytes for any number of workers.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mrm/campaign.hpp"
#include "mrm/scenario.hpp"

namespace mrm {

enum class TuningScale { linear, log };

// One tuned gain: the same value for every joint, searched in [lo, hi].
struct TunedGain {
  std::string name;
  double lo = 0.0, hi = 0.0;
  TuningScale scale = TuningScale::linear;
  SourceLocation where;
};

struct TuningController {
  std::string name;             // output directory, history rows, held-out entry NAME_tuned
  ControllerSpec spec;          // type, preset, the fixed gains and options
  std::vector<TunedGain> tuned; // file order: the decision vector's order
};

enum class ObjectiveForm { single, pareto };

// docs/tuning.md "The objective". Per training episode (duration T, total RMSE r in rad, total
// variation of u summed over the joints V in N m, so V/T in N m/s):
//   single: min(r + chattering_weight V/T, rmse_cap); diverged at t_d: rmse_cap (2 - t_d/(2T))
//   pareto: (min(r, rmse_cap), min(V/T, tv_cap)); diverged: (rmse_cap, tv_cap) x (2 - t_d/(2T))
// summed over the episodes; gains the controller rejects cost 2 rmse_cap (and 2 tv_cap) per
// episode. So a diverged episode costs at least 1.5 times what any finished one can.
struct TuningObjective {
  ObjectiveForm form = ObjectiveForm::single;
  double chattering_weight = 1e-6;  // rad per N m/s
  double rmse_cap = 100.0;          // rad
  double tv_cap = 1e6;              // N m/s
};

// One episode's cost from its metric row (metric_columns(dof) order; T = duration in s).
double episode_cost_single(const std::vector<double>& metrics, int dof, double duration, const TuningObjective& o);
std::array<double, 2> episode_cost_pareto(const std::vector<double>& metrics, int dof, double duration,
                                          const TuningObjective& o);

struct TuningAlgorithm {
  std::string name = "cmaes";  // cmaes, pso_gen, sade (single); nsga2 (pareto)
  long population = 20;
};

// One fault class: a campaign file (its base, episodes, seed and draws; its `controllers` are
// not used for training).
struct TuningCampaign {
  std::string name;
  CampaignSpec spec;
  SourceLocation where;
};

struct TuningSpec {
  std::string file;
  std::vector<TuningCampaign> training;
  std::vector<TuningCampaign> held_out;  // empty: no held-out verdict; else the training classes
  long budget = 0;                        // objective evaluations per controller
  std::uint64_t seed = 0;
  TuningAlgorithm algorithm;
  TuningObjective objective;
  std::vector<TuningController> controllers;
  int dof = 0;

  long generations() const { return budget / algorithm.population - 1; }
  long training_episodes() const;
};

// Parses and checks a tuning file (strict, InputError FILE:LINE: KEY: EXPECTED), loads its
// campaign files and builds every controller at the middle of its ranges. Nothing runs.
TuningSpec load_tuning_file(const std::string& path);

// The gain values of decision vector x (each component in [0, 1], mapped onto [lo, hi]
// linearly or logarithmically).
std::vector<double> gains_of(const TuningController& c, const std::vector<double>& x);
// The controller block with the tuned gains set to `values` (gains_of order).
ControllerSpec spec_with(const TuningController& c, const std::vector<double>& values);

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
// candidates x training episodes. on_progress(controller, evaluations done): with 0 as each
// controller starts, then after each batch.
TuningResult run_tuning(const TuningSpec& spec, int workers,
                        const std::function<void(std::size_t, long)>& on_progress = {});

// The held-out campaign of class k: its own controllers, then NAME_tuned per tuned controller.
CampaignSpec held_out_campaign(const TuningSpec& spec, const TuningResult& result, std::size_t k);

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
