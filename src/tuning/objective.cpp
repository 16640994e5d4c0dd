// The tuning objective (docs/tuning.md "The objective"): candidates' gains from their decision
// vectors, each candidate run on every training episode, and the penalised costs.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "internal.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"

namespace mrm {
namespace {

struct MetricIndex {
  std::size_t rmse_total, diverged, diverged_at;
  std::vector<std::size_t> total_variation;  // u_total_variation{j}
  explicit MetricIndex(int dof) {
    const auto cols = metric_columns(dof);
    auto at = [&](const std::string& n) {
      return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), n) - cols.begin());
    };
    rmse_total = at("rmse_total");
    diverged = at("diverged");
    diverged_at = at("diverged_at_s");
    for (int j = 1; j <= dof; ++j) total_variation.push_back(at("u_total_variation" + std::to_string(j)));
  }
};

// 2 - t_d / (2T) in [1.5, 2]: a divergence costs more than any capped finished episode, and an
// earlier one more than a later one.
double divergence_factor(double diverged_at, double duration) {
  return std::isfinite(diverged_at) ? 2.0 - 0.5 * std::clamp(diverged_at / duration, 0.0, 1.0) : 2.0;
}

double capped(double x, double cap) { return std::isfinite(x) ? std::min(x, cap) : cap; }

// The total variation of u summed over the joints per second of the episode, N m/s (motor side).
double total_variation_rate(const std::vector<double>& m, const MetricIndex& ix, double duration) {
  double v = 0.0;
  for (std::size_t k : ix.total_variation) v += m[k];
  return v / duration;
}

}  // namespace

double episode_cost_single(const std::vector<double>& m, int dof, double duration, const TuningObjective& o) {
  const MetricIndex ix(dof);
  if (m[ix.diverged] != 0.0) return o.rmse_cap * divergence_factor(m[ix.diverged_at], duration);
  return capped(m[ix.rmse_total] + o.chattering_weight * total_variation_rate(m, ix, duration), o.rmse_cap);
}

std::array<double, 2> episode_cost_pareto(const std::vector<double>& m, int dof, double duration,
                                          const TuningObjective& o) {
  const MetricIndex ix(dof);
  if (m[ix.diverged] != 0.0) {
    const double f = divergence_factor(m[ix.diverged_at], duration);
    return {o.rmse_cap * f, o.tv_cap * f};
  }
  return {capped(m[ix.rmse_total], o.rmse_cap), capped(total_variation_rate(m, ix, duration), o.tv_cap)};
}

std::vector<Scenario> training_scenarios(const TuningSpec& spec) {
  std::vector<Scenario> out;
  for (const auto& t : spec.training)
    for (long e = 0; e < t.spec.episode_count(); ++e) out.push_back(episode_scenario(t.spec, e, 0));
  return out;
}

std::vector<Evaluation> evaluate_candidates(const TuningSpec& spec, const TuningController& c,
                                            const std::vector<Scenario>& episodes,
                                            const std::vector<std::vector<double>>& xs, int workers) {
  const long ne = static_cast<long>(episodes.size());
  const long n = static_cast<long>(xs.size()) * ne;
  std::vector<ControllerSpec> specs;
  for (const auto& x : xs) specs.push_back(spec_with(c, gains_of(c, x)));
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(n));  // empty row: invalid gains
  std::atomic<long> next{0};
  parallel_for(
      workers,
      [&] {
        const long i = next++;
        return i < n ? i : -1;
      },
      [&](long i) {
        Scenario sc = episodes[static_cast<std::size_t>(i % ne)];
        sc.controller = specs[static_cast<std::size_t>(i / ne)];
        try {
          rows[static_cast<std::size_t>(i)] = run_metrics(std::move(sc));
        } catch (const InputError&) {
          // the controller rejects these gains (e.g. alpha1 <= alpha2): counted below
        }
      });
  std::vector<Evaluation> out(xs.size());
  const bool pareto = spec.objective.form == ObjectiveForm::pareto;
  const MetricIndex ix(spec.dof);
  for (std::size_t k = 0; k < xs.size(); ++k) {
    Evaluation& ev = out[k];
    ev.gains = gains_of(c, xs[k]);
    ev.objectives.assign(pareto ? 2 : 1, 0.0);
    for (long e = 0; e < ne; ++e)
      ev.invalid = ev.invalid || rows[k * static_cast<std::size_t>(ne) + static_cast<std::size_t>(e)].empty();
    for (long e = 0; e < ne; ++e) {
      const auto& m = rows[k * static_cast<std::size_t>(ne) + static_cast<std::size_t>(e)];
      const double T = episodes[static_cast<std::size_t>(e)].simulation.duration;
      if (ev.invalid) {
        ev.objectives[0] += 2.0 * spec.objective.rmse_cap;
        if (pareto) ev.objectives[1] += 2.0 * spec.objective.tv_cap;
        continue;
      }
      ev.diverged += m[ix.diverged] != 0.0;
      if (pareto) {
        const auto f = episode_cost_pareto(m, spec.dof, T, spec.objective);
        ev.objectives[0] += f[0];
        ev.objectives[1] += f[1];
      } else {
        ev.objectives[0] += episode_cost_single(m, spec.dof, T, spec.objective);
      }
    }
  }
  return out;
}

}  // namespace mrm
