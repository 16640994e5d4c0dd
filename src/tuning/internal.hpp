#pragma once
// Private helpers shared by the tuner's source files (not installed).
#include <vector>

#include "mrm/tuning/tuning.hpp"

namespace mrm {

// The training episodes of every class, in class then episode order, each loaded once (the
// candidates only replace the controller).
std::vector<Scenario> training_scenarios(const TuningSpec& spec);

// Each candidate x (decision vector in [0, 1]^n) of controller c run on every training episode;
// the (candidate, episode) runs are spread over `workers` threads, the costs summed in episode
// order afterwards, so the result does not depend on `workers`. With lanes > 1 each worker runs
// up to `lanes` of them in lockstep (run_all; plugins and Python controllers one at a time): the
// same bits.
std::vector<Evaluation> evaluate_candidates(const TuningSpec& spec, const TuningController& c,
                                            const std::vector<Scenario>& episodes,
                                            const std::vector<std::vector<double>>& xs, int workers, int lanes);

}  // namespace mrm
