// Tuning files: parsing and checking (docs/tuning.md). The campaign files they name are loaded
// and checked by the campaign loader; every controller is built once at the middle of its ranges
// so that an unknown gain or a bad fixed gain fails here, before anything runs.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/core/words.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/io/tuning_file.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/run.hpp"
#include "yaml_reader.hpp"

namespace mrm {

namespace {
void provenance_merge(std::vector<SourceDigest>& into, const std::vector<SourceDigest>& more) {
  for (const SourceDigest& f : more) {
    bool seen = false;
    for (const SourceDigest& g : into) seen = seen || g.path == f.path;
    if (!seen) into.push_back(f);
  }
}
}  // namespace
namespace {

using io::Map;
using io::Range;
using io::Value;

const std::vector<std::string> kTopKeys{"training", "held_out",  "held_out_front", "budget",
                                        "seed",     "algorithm", "objective",      "controllers"};

struct AlgorithmRule {
  const char* name;
  long min_population;
  long population_multiple;
  ObjectiveForm form;
};
// pagmo2's own limits on the population (it throws on fewer), and which objective form each solves.
const AlgorithmRule kAlgorithms[] = {
    {"cmaes", 5, 1, ObjectiveForm::single},
    {"pso_gen", 2, 1, ObjectiveForm::single},
    {"sade", 7, 1, ObjectiveForm::single},
    {"nsga2", 8, 4, ObjectiveForm::pareto},
};

std::string resolve(const std::string& file, const std::string& rel) {
  const std::filesystem::path p(rel);
  return p.is_absolute() ? rel : (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

// A word usable as a directory name and a CSV field.
std::string read_name(const Value& v, const std::string& what) {
  std::string s = io::read_string(v, what);
  bool ok = !s.empty() && s.size() <= 64;
  for (const char c : s) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (!ok) v.fail_got(what + ": letters, digits, '_' or '-', at most 64 characters");
  return s;
}

// class name -> campaign file, in file order.
std::vector<TuningCampaign> read_campaigns(const Value& v, const std::string& file) {
  const std::string what = "a map of fault class: campaign file (relative to the tuning file)";
  const Map m(v, what);
  if (m.entries().empty()) v.fail_got(what + ", not empty");
  std::vector<TuningCampaign> out;
  for (const auto& e : m.entries()) {
    read_name(Value(io::make_scalar(e.name), e.value.file(), e.value.key(), e.key_line), "a fault class name");
    TuningCampaign c;
    c.name = e.name;
    c.where = e.value.where();
    c.spec = load_campaign_file(resolve(file, io::read_path(e.value, "a campaign file path")));
    for (const auto* axes : {&c.spec.grid, &c.spec.vary})
      for (const auto& a : *axes)
        if (a.path.rfind("controller.", 0) == 0)
          throw InputError(a.where, "a path outside controller (the tuner sets each candidate's controller)");
    out.push_back(std::move(c));
  }
  return out;
}

bool same_axes(const std::vector<CampaignAxis>& a, const std::vector<CampaignAxis>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const CampaignAxis &x = a[i], &y = b[i];
    if (x.path != y.path || x.kind != y.kind || x.values != y.values) return false;
    for (const auto& [p, q] : {std::pair{x.a, y.a}, {x.b, y.b}, {x.lo, y.lo}, {x.hi, y.hi}})
      if (!(p == q || (std::isnan(p) && std::isnan(q)))) return false;
  }
  return true;
}

// A held-out class is its training class drawn again: the same base, grid and distributions,
// another seed.
void check_held_out(const std::vector<TuningCampaign>& training, const std::vector<TuningCampaign>& held) {
  for (std::size_t k = 0; k < held.size(); ++k) {
    const TuningCampaign& h = held[k];
    if (k >= training.size() || training[k].name != h.name)
      throw InputError(h.where, "the training classes in the same order (" +
                                    (k < training.size() ? training[k].name : std::string("none left")) +
                                    " here); got " + h.name);
    const CampaignSpec &t = training[k].spec, &s = h.spec;
    if (t.base != s.base || !same_axes(t.grid, s.grid) || !same_axes(t.vary, s.vary))
      throw InputError(h.where,
                       "a campaign with the training campaign's base, grid and vary (the same "
                       "distributions, drawn again); " +
                           s.file + " differs from " + t.file);
    if (t.seed == s.seed)
      throw InputError(h.where,
                       "a campaign with another seed than its training campaign; both have " + std::to_string(s.seed));
  }
  if (held.size() != training.size())
    throw InputError(held.empty() ? SourceLocation{} : held.back().where,
                     "one held-out campaign per training class (" + std::to_string(training.size()) + ")");
}

// Each front point adds its controller to every held-out campaign: a bound on that cost.
constexpr long kMaxHeldOutFront = 64;

TunedGain read_tuned(const Map::Entry& e) {
  TunedGain g;
  g.name = e.name;
  g.where = e.value.where();
  const std::string what = "a map {range: [lo, hi], scale: linear | log}";
  const Map m(e.value, {"range", "scale"}, what);
  const std::string rexp = "a list [lo, hi] of 2 finite numbers with lo < hi (0 < lo with scale log)";
  const Value rv = m.require("range", rexp);
  const auto r = io::read_numbers(rv, 2, Range::any, "", rexp);
  if (auto sv = m.get("scale"))
    g.scale = io::read_choice(*sv, {"linear", "log"}) == "log" ? TuningScale::log : TuningScale::linear;
  if (!(r[0] < r[1]) || (g.scale == TuningScale::log && !(r[0] > 0.0)))
    rv.fail(rexp + "; got [" + fmt_number(r[0]) + ", " + fmt_number(r[1]) + "]");
  g.lo = r[0];
  g.hi = r[1];
  return g;
}

// An entry: a controller block (the scenario loader's reader) with a name and the tuned gains.
TuningController read_controller(const Value& v, int dof, const std::vector<NamedConstant>& params) {
  const Map m(v, {"name", "type", "preset", "torque", "gains", "options", "tune", "library"},
              "a controller: a map {name, type, preset, gains, options, tune} (plugin: and library)");
  if (auto tv = m.get("type")) (void)io::read_choice(*tv, controller_types_in_files());
  TuningController c;
  c.spec = read_controller_block(v, dof, params, {"name", "tune"});
  c.name = c.spec.type;
  if (auto nv = m.get("name")) c.name = read_name(*nv, "a name (its output directory and rows)");
  const std::string texp = "a non-empty map of gain: {range: [lo, hi], scale: linear | log}";
  const Value tv = m.require("tune", texp);
  const Map t(tv, texp);
  if (t.entries().empty()) tv.fail_got(texp);
  for (const auto& e : t.entries()) {
    for (const auto& fixed : c.spec.gains)
      if (fixed.name == e.name)
        e.value.fail("a gain that is not also fixed in gains (" + fixed.where.key + "); tune it or fix it");
    c.tuned.push_back(read_tuned(e));
  }
  return c;
}

void read_algorithm(const Value& v, TuningSpec& s) {
  const std::string what = "a map {name, population}";
  const Map m(v, {"name", "population"}, what);
  std::vector<std::string> names;
  for (const auto& a : kAlgorithms) names.emplace_back(a.name);
  if (auto nv = m.get("name")) s.algorithm.name = io::read_choice(*nv, names);
  if (auto pv = m.get("population"))
    s.algorithm.population = io::read_integer<long>(*pv, 1, "candidates per generation");
  for (const auto& a : kAlgorithms) {
    if (s.algorithm.name != a.name) continue;
    if (s.algorithm.population < a.min_population || s.algorithm.population % a.population_multiple != 0)
      throw InputError(
          m.where_of("population"),
          "a population of at least " + std::to_string(a.min_population) +
              (a.population_multiple > 1 ? ", a multiple of " + std::to_string(a.population_multiple) : "") + " for " +
              a.name + "; got " + std::to_string(s.algorithm.population));
    if (a.form != s.objective.form)
      throw InputError(m.where_of("name"),
                       std::string("an algorithm for the ") +
                           (s.objective.form == ObjectiveForm::pareto ? "pareto objective (nsga2)"
                                                                      : "single objective (cmaes, pso_gen, sade)") +
                           "; got " + a.name);
  }
}

void read_objective(const Value& v, TuningObjective& o) {
  const Map m(v, {"form", "chattering_weight", "rmse_cap", "tv_cap"},
              "a map {form, chattering_weight, rmse_cap, tv_cap}");
  if (auto x = m.get("form"))
    o.form = io::read_choice(*x, {"single", "pareto"}) == "pareto" ? ObjectiveForm::pareto : ObjectiveForm::single;
  if (auto x = m.get("chattering_weight"))
    o.chattering_weight = io::read_number(*x, Range::non_negative, "rad per N m/s");
  if (auto x = m.get("rmse_cap")) o.rmse_cap = io::read_number(*x, Range::positive, "rad");
  if (auto x = m.get("tv_cap")) o.tv_cap = io::read_number(*x, Range::positive, "N m/s");
}

}  // namespace

long TuningSpec::training_episodes() const {
  long n = 0;
  for (const auto& t : training) n += t.spec.episode_count();
  return n;
}

TuningSpec load_tuning_file(const std::string& path, const ExternalControllers& external) {
  const std::string text = io::read_text_file(path, "tuning file");
  const Value top = io::parse_document(text, path, "tuning file", io::join(kTopKeys));
  const Map m(top, kTopKeys, "a map with keys " + io::join(kTopKeys));
  TuningSpec s;
  s.sources.push_back(SourceDigest{path, sha256_hex(text)});
  s.file = path;
  s.training = read_campaigns(m.require("training", "a map of fault class: campaign file"), path);
  if (auto v = m.get("held_out")) {
    s.held_out = read_campaigns(*v, path);
    check_held_out(s.training, s.held_out);
  }
  s.seed = io::read_unsigned(m.require("seed", "an integer >= 0 (the optimiser's seed)"));
  if (auto v = m.get("objective")) read_objective(*v, s.objective);
  if (s.objective.form == ObjectiveForm::pareto) s.algorithm.name = "nsga2";  // the default for two objectives
  if (auto v = m.get("algorithm")) read_algorithm(*v, s);
  if (auto v = m.get("held_out_front")) {
    if (s.objective.form != ObjectiveForm::pareto)
      v->fail("only with objective.form: pareto (the front's points run on the held-out campaigns)");
    if (s.held_out.empty()) v->fail("only with held_out (the campaigns the front's points run on)");
    s.held_out_front = io::read_integer_in(*v, 1, kMaxHeldOutFront, "front points per controller");
  }
  const Value budget_value = m.require("budget", "objective evaluations per controller (an integer)");
  s.budget = static_cast<long>(io::read_integer_in(budget_value, 1, kMaxTuningBudget, "evaluations"));
  const long pop = s.algorithm.population;
  if (s.budget % pop != 0 || s.budget < 2 * pop)
    budget_value.fail("a multiple of the population (" + std::to_string(pop) +
                      ") of at least 2 populations (the first "
                      "one and one generation); got " +
                      std::to_string(s.budget));

  // Every class has the same joints (the controller blocks are read for that many).
  for (const auto* set : {&s.training, &s.held_out})
    for (const auto& c : *set) {
      const int dof = validate_campaign(c.spec, 0);
      if (s.dof == 0) s.dof = dof;
      if (dof != s.dof)
        throw InputError(c.where, "a campaign on an arm with " + std::to_string(s.dof) + " joints (as " +
                                      s.training.front().name + "); got " + std::to_string(dof));
    }
  Scenario first = episode_scenario(s.training.front().spec, 0, 0);

  const std::string cexp = "a non-empty list of controllers to tune";
  std::set<std::string> names;
  for (const Value& v : io::read_list(m.require("controllers", cexp), -1, cexp)) {
    TuningController c = read_controller(v, s.dof, first.parameters);
    if (!names.insert(c.name).second) v.fail("a name not used before in the list; got \"" + c.name + "\" again");
    for (const ExternalController& e : external) {
      if (e.name != c.name) continue;
      if (c.spec.type != kExternalControllerType)
        throw InputError(c.spec.where, "type python for the Python class given as controllers={\"" + c.name +
                                           "\": Class}; this entry is \"" + excerpt(c.spec.type) + "\"");
      bind_external(c.spec, e.factory);
      if (!e.factory->source_file().empty())
        provenance_merge(s.sources, {SourceDigest{e.factory->source_file(), e.factory->source_sha256()}});
    }
    if (c.spec.type == kExternalControllerType && !c.spec.external && !external.empty())
      throw InputError(c.spec.where, "a Python class for this type: python entry, given as controllers={\"" + c.name +
                                         "\": Class} (the entry's name, default python)");
    s.controllers.push_back(std::move(c));
  }
  for (const ExternalController& e : external)
    if (names.count(e.name) == 0)
      throw InputError(path, 0, "controllers",
                       "an entry {name: " + e.name +
                           ", type: python, tune: {GAIN: {range: [lo, hi]}}} for the "
                           "Python class given as controllers={\"" +
                           e.name + "\": Class} (its gains' ranges)");
  // Each controller builds at the middle of its ranges.
  for (const auto& c : s.controllers) {
    first.controller = spec_with(c, gains_of(c, std::vector<double>(c.tuned.size(), 0.5)));
    make_simulator(first);
  }
  // The held-out entries NAME_tuned must not clash with a held-out campaign's own names.
  for (const auto& h : s.held_out)
    for (const auto& c : s.controllers)
      for (const auto& own : h.spec.controllers)
        if (own.name == c.name + "_tuned")
          throw InputError(own.where, "a name other than " + own.name + " (the tuner adds " + own.name + ")");
  return s;
}

std::vector<double> gains_of(const TuningController& c, const std::vector<double>& x) {
  std::vector<double> g(c.tuned.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const TunedGain& t = c.tuned[i];
    const double u = std::clamp(x[i], 0.0, 1.0);
    g[i] = t.scale == TuningScale::log ? std::exp(std::log(t.lo) + (std::log(t.hi) - std::log(t.lo)) * u)
                                       : t.lo + (t.hi - t.lo) * u;
    // The ends exactly (an optimiser that forces bounds often sits on them), nothing beyond.
    g[i] = u == 0.0 ? t.lo : u == 1.0 ? t.hi : std::clamp(g[i], t.lo, t.hi);
  }
  return g;
}

ControllerSpec spec_with(const TuningController& c, const std::vector<double>& values) {
  ControllerSpec s = c.spec;
  for (std::size_t i = 0; i < c.tuned.size(); ++i) s.gains.push_back({c.tuned[i].name, {values[i]}, c.tuned[i].where});
  return s;
}

}  // namespace mrm
