// The optimisation itself is pagmo2's (docs/tuning.md "Algorithms"): this file only wraps the
// training objective as a pagmo problem on [0, 1]^n (each gain's range mapped linearly or
// logarithmically), picks the algorithm, and records every evaluation in order.
//
// Parallelism: pagmo hands a whole population to batch_fitness() (through member_bfe, for the
// algorithms that take a batch evaluator, and for the first population of every algorithm);
// CMA-ES and SaDE ask for one candidate at a time. Either way evaluate_candidates() spreads the
// (candidate, episode) runs over the workers, each taking up to `lanes` of them in lockstep, and
// nothing pagmo sees depends on either number.
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <memory>
#include <stdexcept>

#include "internal.hpp"
#include "mrm/core/hashing.hpp"

namespace mrm {
namespace {

struct Context {
  const TuningSpec& spec;
  const TuningController& controller;
  const std::vector<Scenario>& episodes;
  int workers;
  int lanes;
  std::vector<Evaluation> history;
  std::function<void(long)> on_batch;
};

// A pagmo user-defined problem. pagmo copies it; the copies share the context.
struct TuningProblem {
  std::shared_ptr<Context> ctx;

  pagmo::vector_double::size_type dimension() const { return ctx->controller.tuned.size(); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension(), 0.0), pagmo::vector_double(dimension(), 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return ctx->spec.objective.form == ObjectiveForm::pareto ? 2 : 1; }
  std::string get_name() const { return "mrm-ftc tuning of " + ctx->controller.name; }

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return batch_fitness(x); }
  bool has_batch_fitness() const { return true; }
  // dvs: the candidates one after another; returns their objectives one after another.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = dimension();
    std::vector<std::vector<double>> xs;
    for (std::size_t i = 0; i + n <= dvs.size(); i += n)
      xs.emplace_back(dvs.begin() + static_cast<long>(i), dvs.begin() + static_cast<long>(i + n));
    std::vector<Evaluation> evs =
        evaluate_candidates(ctx->spec, ctx->controller, ctx->episodes, xs, ctx->workers, ctx->lanes);
    pagmo::vector_double f;
    for (auto& ev : evs) {
      f.insert(f.end(), ev.objectives.begin(), ev.objectives.end());
      ctx->history.push_back(std::move(ev));
    }
    if (ctx->on_batch) ctx->on_batch(static_cast<long>(ctx->history.size()));
    return f;
  }
};

pagmo::algorithm make_algorithm(const TuningSpec& spec, std::size_t dimension, unsigned seed) {
  const auto gens = static_cast<unsigned>(spec.generations());
  const std::string& name = spec.algorithm.name;
  const pagmo::bfe batch{pagmo::member_bfe{}};
  // Tolerances 0: no early stop, every controller spends the whole budget.
  if (name == "cmaes") return pagmo::algorithm{pagmo::cmaes(gens, -1, -1, -1, -1, 0.3, 0.0, 0.0, false, true, seed)};
  if (name == "sade") return pagmo::algorithm{pagmo::sade(gens, 2u, 1u, 0.0, 0.0, false, seed)};
  if (name == "pso_gen") {
    pagmo::pso_gen a(gens, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
    a.set_bfe(batch);
    return pagmo::algorithm{a};
  }
  if (name == "nsga2") {
    // Mutation probability 1/n (one gain per child on average; pagmo's default 0.01 assumes many).
    pagmo::nsga2 a(gens, 0.95, 10.0, 1.0 / static_cast<double>(dimension), 50.0, seed);
    a.set_bfe(batch);
    return pagmo::algorithm{a};
  }
  throw std::logic_error("tuning: unknown algorithm " + name);
}

double weighted(const Evaluation& ev, double w) {
  return ev.objectives[0] + (ev.objectives.size() > 1 ? w * ev.objectives[1] : 0.0);
}

ControllerTuning tune_one(const TuningSpec& spec, std::size_t index, const std::vector<Scenario>& episodes, int workers,
                          int lanes, const std::function<void(std::size_t, long)>& on_progress) {
  const TuningController& c = spec.controllers[index];
  auto ctx = std::make_shared<Context>(Context{spec, c, episodes, workers, lanes, {}, {}});
  ctx->history.reserve(static_cast<std::size_t>(spec.budget));
  if (on_progress) {
    on_progress(index, 0);
    ctx->on_batch = [&](long done) { on_progress(index, done); };
  }
  // Two independent 32-bit seeds per controller (pagmo takes unsigned) from (seed, controller index).
  const std::uint64_t h = splitmix64(spec.seed ^ splitmix64(index + 1));
  const auto pop_seed = static_cast<unsigned>(h & 0xffffffffu), algo_seed = static_cast<unsigned>(h >> 32);

  pagmo::problem prob{TuningProblem{ctx}};
  pagmo::population pop{prob, pagmo::bfe{pagmo::member_bfe{}},
                        static_cast<pagmo::population::size_type>(spec.algorithm.population), pop_seed};
  pagmo::algorithm algo = make_algorithm(spec, c.tuned.size(), algo_seed);
  pop = algo.evolve(pop);

  ControllerTuning t;
  t.history = std::move(ctx->history);
  const double w = spec.objective.chattering_weight;
  if (spec.objective.form == ObjectiveForm::pareto) {
    std::vector<pagmo::vector_double> points;
    std::vector<std::size_t> valid;
    for (std::size_t i = 0; i < t.history.size(); ++i)
      if (!t.history[i].invalid) {
        points.push_back(t.history[i].objectives);
        valid.push_back(i);
      }
    if (!points.empty())
      for (auto k : pagmo::non_dominated_front_2d(points)) t.front.push_back(valid[k]);
    // By total RMSE, then evaluation order; repeated points (the same objectives) once.
    std::sort(t.front.begin(), t.front.end(), [&](std::size_t a, std::size_t b) {
      const auto &fa = t.history[a].objectives, &fb = t.history[b].objectives;
      return fa != fb ? fa < fb : a < b;
    });
    t.front.erase(
        std::unique(t.front.begin(), t.front.end(),
                    [&](std::size_t a, std::size_t b) { return t.history[a].objectives == t.history[b].objectives; }),
        t.front.end());
  }
  const std::vector<std::size_t>& pool = t.front;
  t.best = 0;
  if (!pool.empty()) {
    t.best = pool.front();
    for (std::size_t i : pool)
      if (weighted(t.history[i], w) < weighted(t.history[t.best], w)) t.best = i;
  } else {
    for (std::size_t i = 1; i < t.history.size(); ++i)
      if (weighted(t.history[i], w) < weighted(t.history[t.best], w)) t.best = i;
  }
  return t;
}

}  // namespace

TuningResult run_tuning(const TuningSpec& spec, int workers, int lanes,
                        const std::function<void(std::size_t, long)>& on_progress) {
  if (lanes < 1 || lanes > kMaxLanes) throw std::invalid_argument("run_tuning: lanes out of range");
  const std::vector<Scenario> episodes = training_scenarios(spec);
  TuningResult r;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c)
    r.controllers.push_back(tune_one(spec, c, episodes, workers, lanes, on_progress));
  return r;
}

}  // namespace mrm
