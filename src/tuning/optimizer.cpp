// The optimisation itself is pagmo2's (docs/tuning.md "Algorithms"): this file only wraps the
// training objective as a pagmo problem on [0, 1]^n (each gain's range mapped linearly or
// logarithmically), picks the algorithm, and records every evaluation in order.
//
// Parallelism: pagmo hands a whole population to batch_fitness() (through member_bfe, for the
// algorithms that take a batch evaluator, and for the first population of every algorithm);
// pagmo 2.18's CMA-ES and SaDE ask for one candidate at a time. CMA-ES is run one generation per
// evolve() (its memory on), and each generation twice: a scout copy of the algorithm (its state
// and random engine) evolves a copy of the population once with placeholder objectives, which
// names the generation's candidates (CMA-ES draws them all before it evaluates any); they are
// evaluated together, and the algorithm itself then evolves the population, each candidate it
// asks for answered from those results (evolve_cmaes_by_generations). Either way
// evaluate_candidates() spreads the (candidate, episode) runs over the workers, each taking up to
// `lanes` of them in lockstep, and nothing pagmo sees depends on either number or on the scout.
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

#include <algorithm>
#include <atomic>
#include <memory>
#include <stdexcept>

#include "internal.hpp"
#include "mrm/core/hashing.hpp"

namespace mrm {
namespace {

std::atomic<bool> whole_generations{true};                    // cmaes_whole_generations_for_tests
std::atomic<long> generations_together{0}, answered_late{0};  // cmaes_generation_counts_for_tests

// What batch_fitness does with the candidates pagmo hands it.
enum class Pass {
  evaluate,  // run them now, record them in the history
  scout,     // note them in `scouted` and answer placeholders: nothing is run or recorded
  answer,    // take their results from `answers` (run earlier), in order, and record them
};

struct Context {
  const TuningSpec& spec;
  const TuningController& controller;
  const std::vector<Scenario>& episodes;
  int workers;
  int lanes;
  std::vector<Evaluation> history;
  std::function<void(long)> on_batch;
  Pass pass = Pass::evaluate;
  std::vector<std::vector<double>> scouted;  // the scout's candidates, in the order it asked
  std::vector<Evaluation> answers;           // their results, in the same order
  std::size_t next_answer = 0;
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
    Context& c = *ctx;
    if (c.pass == Pass::scout) {
      c.scouted.insert(c.scouted.end(), xs.begin(), xs.end());
      return pagmo::vector_double(xs.size() * get_nobj(), 0.0);
    }
    std::vector<Evaluation> evs;
    if (c.pass == Pass::answer && c.next_answer + xs.size() <= c.answers.size() &&
        std::equal(xs.begin(), xs.end(), c.scouted.begin() + static_cast<long>(c.next_answer))) {
      for (std::size_t k = 0; k < xs.size(); ++k) evs.push_back(std::move(c.answers[c.next_answer++]));
    } else {
      // Not what the scout saw (never, for CMA-ES: a test counts these): run them now, the same
      // result, only later.
      if (c.pass == Pass::answer) answered_late += static_cast<long>(xs.size());
      evs = evaluate_candidates(c.spec, c.controller, c.episodes, xs, c.workers, c.lanes);
    }
    pagmo::vector_double f;
    for (auto& ev : evs) {
      f.insert(f.end(), ev.objectives.begin(), ev.objectives.end());
      c.history.push_back(std::move(ev));
    }
    if (c.on_batch) c.on_batch(static_cast<long>(c.history.size()));
    return f;
  }
};

// CMA-ES's constructor with the tuning's settings: `gens` generations per evolve(), its memory
// (state kept from one evolve() to the next) as asked.
pagmo::cmaes make_cmaes(unsigned gens, bool memory, unsigned seed) {
  // Tolerances 0: no early stop, every controller spends the whole budget.
  return pagmo::cmaes(gens, -1, -1, -1, -1, 0.3, 0.0, 0.0, memory, true, seed);
}

pagmo::algorithm make_algorithm(const TuningSpec& spec, std::size_t dimension, unsigned seed) {
  const auto gens = static_cast<unsigned>(spec.generations());
  const std::string& name = spec.algorithm.name;
  const pagmo::bfe batch{pagmo::member_bfe{}};
  if (name == "cmaes") return pagmo::algorithm{make_cmaes(gens, false, seed)};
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

// Whether CMA-ES can run a generation per evolve() with the same result as all generations in one:
// its state (mean, paths, covariance, step size, counters) is kept with memory on, and its random
// engine is a member, but each evolve() makes a new std::normal_distribution, which draws normals
// in pairs and keeps the second for the next call: a generation's population x dimension draws
// leave none kept only when their number is even.
bool cmaes_generations_split(const TuningSpec& spec, std::size_t dimension) {
  return spec.algorithm.name == "cmaes" && whole_generations &&
         (static_cast<unsigned long>(spec.algorithm.population) * dimension) % 2 == 0;
}

// pagmo's CMA-ES on pop for `generations` generations, each generation's candidates evaluated
// together (the file's header): the population, history and random draws of make_cmaes(generations,
// false, seed).evolve(pop).
pagmo::population evolve_cmaes_by_generations(pagmo::population pop, long generations, unsigned seed, Context& ctx) {
  pagmo::algorithm algo{make_cmaes(1u, true, seed)};
  for (long g = 0; g < generations; ++g) {
    ctx.pass = Pass::scout;
    ctx.scouted.clear();
    {
      // A copy on purpose: evolve() is const but advances the algorithm's state and random engine
      // (mutable members), which the algorithm itself must not see.
      pagmo::algorithm scout{algo};  // NOLINT(performance-unnecessary-copy-initialization)
      (void)scout.evolve(pop);       // a copy of the population, placeholder objectives
    }
    ctx.answers = evaluate_candidates(ctx.spec, ctx.controller, ctx.episodes, ctx.scouted, ctx.workers, ctx.lanes);
    ctx.next_answer = 0;
    ctx.pass = Pass::answer;
    pop = algo.evolve(pop);
    ctx.pass = Pass::evaluate;
    ++generations_together;
  }
  return pop;
}

double weighted(const Evaluation& ev, double w) {
  return ev.objectives[0] + (ev.objectives.size() > 1 ? w * ev.objectives[1] : 0.0);
}

ControllerTuning tune_one(const TuningSpec& spec, std::size_t index, const std::vector<Scenario>& episodes, int workers,
                          int lanes, const std::function<void(std::size_t, long)>& on_progress) {
  const TuningController& c = spec.controllers[index];
  auto ctx = std::make_shared<Context>(Context{spec, c, episodes, workers, lanes, {}, {}, Pass::evaluate, {}, {}, 0});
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
  if (cmaes_generations_split(spec, c.tuned.size())) {
    pop = evolve_cmaes_by_generations(pop, spec.generations(), algo_seed, *ctx);
  } else {
    pagmo::algorithm algo = make_algorithm(spec, c.tuned.size(), algo_seed);
    pop = algo.evolve(pop);
  }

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

void cmaes_whole_generations_for_tests(bool on) noexcept { whole_generations = on; }
CmaesGenerationCounts cmaes_generation_counts_for_tests() noexcept { return {generations_together, answered_late}; }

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
