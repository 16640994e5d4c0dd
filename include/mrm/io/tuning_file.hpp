#pragma once
// A tuning file (docs/tuning.md) as parsed and checked: the controllers with the gains to tune and
// their ranges, the objective, the algorithm, the budget and the training and held-out campaigns.
// The tuning layer (mrm/tuning/tuning.hpp) runs it.
#include <cstdint>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/external_controller.hpp"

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
  std::string name;              // output directory, history rows, held-out entry NAME_tuned
  ControllerSpec spec;           // type, preset, the fixed gains and options
  std::vector<TunedGain> tuned;  // file order: the decision vector's order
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

// The most objective evaluations per controller (`budget`): a fixed number, the same on every
// machine, that one machine can run (docs/tuning.md).
inline constexpr long kMaxTuningBudget = 100000;

struct TuningSpec {
  std::string file;
  std::vector<TuningCampaign> training;
  std::vector<TuningCampaign> held_out;  // empty: no held-out verdict; else the training classes
  long budget = 0;                       // objective evaluations per controller
  std::uint64_t seed = 0;
  TuningAlgorithm algorithm;
  TuningObjective objective;
  std::vector<TuningController> controllers;
  // Two objectives: up to this many points of each controller's front (spread evenly along it,
  // both ends included) also run on every held-out campaign (0: none). docs/tuning.md.
  long held_out_front = 0;
  int dof = 0;
  // The tuning file's own digest (each campaign's files are in its CampaignSpec::sources).
  std::vector<SourceDigest> sources;

  long generations() const { return budget / algorithm.population - 1; }
  long training_episodes() const;
};

// Parses and checks a tuning file (strict, InputError FILE:LINE: KEY: EXPECTED), loads its
// campaign files and builds every controller at the middle of its ranges. Nothing runs.
// mrm_ftc.tune(..., controllers={name: Class}): each class binds the `type: python` entry of its
// name (an InputError for a class without one, or whose entry has another type; docs/python.md).
TuningSpec load_tuning_file(const std::string& path, const ExternalControllers& external = {});

// The gain values of decision vector x (each component in [0, 1], mapped onto [lo, hi]
// linearly or logarithmically).
std::vector<double> gains_of(const TuningController& c, const std::vector<double>& x);
// The controller block with the tuned gains set to `values` (gains_of order).
ControllerSpec spec_with(const TuningController& c, const std::vector<double>& values);

}  // namespace mrm
