// The tuning objective (docs/tuning.md "The objective"): candidates' gains from their decision
// vectors, each candidate run on every training episode, and the penalised costs.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include "internal.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "mrm/simulation/lockstep.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm {
namespace {

// 2 - t_d / (2T) in [1.5, 2]: a divergence costs more than any capped finished episode, and an
// earlier one more than a later one.
double divergence_factor(double diverged_at, double duration) {
  return std::isfinite(diverged_at) ? 2.0 - 0.5 * std::clamp(diverged_at / duration, 0.0, 1.0) : 2.0;
}

double capped(double x, double cap) { return std::isfinite(x) ? std::min(x, cap) : cap; }

// The total variation of u summed over the joints per second of the episode, N m/s (motor side).
double total_variation_rate(const EpisodeMetrics& m, double duration) { return m.u_total_variation() / duration; }

}  // namespace

double episode_cost_single(const EpisodeMetrics& m, double duration, const TuningObjective& o) {
  if (m.diverged) return o.rmse_cap * divergence_factor(m.diverged_at, duration);
  return capped(m.rmse_total + o.chattering_weight * total_variation_rate(m, duration), o.rmse_cap);
}

std::array<double, 2> episode_cost_pareto(const EpisodeMetrics& m, double duration, const TuningObjective& o) {
  if (m.diverged) {
    const double f = divergence_factor(m.diverged_at, duration);
    return {o.rmse_cap * f, o.tv_cap * f};
  }
  return {capped(m.rmse_total, o.rmse_cap), capped(total_variation_rate(m, duration), o.tv_cap)};
}

std::vector<Scenario> training_scenarios(const TuningSpec& spec) {
  std::vector<Scenario> out;
  for (const auto& t : spec.training)
    for (long e = 0; e < t.spec.episode_count(); ++e) out.push_back(episode_scenario(t.spec, e, 0));
  return out;
}

std::vector<Evaluation> evaluate_candidates(const TuningSpec& spec, const TuningController& c,
                                            const std::vector<Scenario>& episodes,
                                            const std::vector<std::vector<double>>& xs, int workers, int lanes) {
  const long ne = static_cast<long>(episodes.size());
  const long n = static_cast<long>(xs.size()) * ne;
  std::vector<ControllerSpec> specs;
  specs.reserve(xs.size());
  for (const auto& x : xs) specs.push_back(spec_with(c, gains_of(c, x)));
  std::vector<EpisodeMetrics> rows(static_cast<std::size_t>(n));  // no joints: invalid gains
  auto scenario = [&](long i) {
    Scenario sc = episodes[static_cast<std::size_t>(i % ne)];
    sc.controller = specs[static_cast<std::size_t>(i / ne)];
    return sc;
  };
  // Plugins and Python controllers run one at a time, as in a campaign (runner.cpp, batches()).
  const bool alone = c.spec.type == "plugin" || c.spec.type == kExternalControllerType;
  // So does a call too small to give every worker a full batch (one candidate a call: SaDE, and
  // CMA-ES where its generations cannot be split, optimizer.cpp): 9 runs in batches of 5 and 4
  // took longer than one at a time (the full fair comparison's tuning before whole generations:
  // 0.94x, docs/performance.md "Tuning"). The runs' metrics are the same.
  const bool fills = n >= static_cast<long>(std::max(1, workers)) * lanes;
  if (lanes <= 1 || alone || !fills) {
    parallel_for_each(workers, n, [&](long i) {
      try {
        rows[static_cast<std::size_t>(i)] = run_metrics(scenario(i));
      } catch (const InputError&) {
        // the controller rejects these gains (e.g. alpha1 <= alpha2): counted below
      }
    });
  } else {
    // In lockstep (mrm/simulation/lockstep.hpp): a worker takes the next batch of consecutive
    // runs, `lanes` of them, the last round split evenly over the workers (lockstep_batch_at, the
    // campaigns' hand-out), and runs them with run_all; each run's metrics are bitwise those of
    // run_metrics. Consecutive in episode-major order (episode 0 of every candidate, then
    // episode 1, ...): a batch's lanes then share their episode (reference, faults,
    // disturbance), which the batch evaluates once per class of lanes (the shared reference),
    // and differ only in the gains.
    const long nc = static_cast<long>(xs.size());
    std::vector<long> starts{0};  // batch b: runs starts[b] .. starts[b + 1] - 1
    while (starts.back() < n) starts.push_back(starts.back() + lockstep_batch_at(n, starts.back(), workers, lanes));
    parallel_for_each(workers, static_cast<long>(starts.size()) - 1, [&](long b) {
      std::vector<std::unique_ptr<Simulator>> sims;
      std::vector<long> of;  // the run of each simulator
      for (long o = starts[static_cast<std::size_t>(b)]; o < starts[static_cast<std::size_t>(b) + 1]; ++o) {
        const long i = (o % nc) * ne + o / nc;  // candidate o % nc, episode o / nc
        try {
          sims.push_back(make_simulator(scenario(i)));
          of.push_back(i);
        } catch (const InputError&) {
          // the controller rejects these gains: counted below
        }
      }
      std::vector<Simulator*> ptrs;
      ptrs.reserve(sims.size());
      for (auto& s : sims) ptrs.push_back(s.get());
      std::vector<RunSummary> summaries = run_all(ptrs, lanes);
      for (std::size_t j = 0; j < summaries.size(); ++j)
        rows[static_cast<std::size_t>(of[j])] = std::move(summaries[j]);
    });
  }
  std::vector<Evaluation> out(xs.size());
  const bool pareto = spec.objective.form == ObjectiveForm::pareto;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    Evaluation& ev = out[k];
    ev.gains = gains_of(c, xs[k]);
    ev.objectives.assign(pareto ? 2 : 1, 0.0);
    for (long e = 0; e < ne; ++e)
      ev.invalid = ev.invalid || rows[k * static_cast<std::size_t>(ne) + static_cast<std::size_t>(e)].joints.empty();
    for (long e = 0; e < ne; ++e) {
      const auto& m = rows[k * static_cast<std::size_t>(ne) + static_cast<std::size_t>(e)];
      const double T = episodes[static_cast<std::size_t>(e)].simulation.duration;
      if (ev.invalid) {
        ev.objectives[0] += 2.0 * spec.objective.rmse_cap;
        if (pareto) ev.objectives[1] += 2.0 * spec.objective.tv_cap;
        continue;
      }
      ev.diverged += m.diverged;
      if (pareto) {
        const auto f = episode_cost_pareto(m, T, spec.objective);
        ev.objectives[0] += f[0];
        ev.objectives[1] += f[1];
      } else {
        ev.objectives[0] += episode_cost_single(m, T, spec.objective);
      }
    }
  }
  return out;
}

}  // namespace mrm
