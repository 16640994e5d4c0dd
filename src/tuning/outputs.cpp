// The tuner's output texts (docs/tuning.md "Outputs") and the held-out campaigns built from its
// result. Numbers are shortest round-trip text, so a tuned gain reads back as the same double.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "internal.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/output/provenance.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm {
namespace {

using Json = nlohmann::ordered_json;

// Every tuned gain name over all controllers, in order of first appearance: history.csv's columns.
std::vector<std::string> gain_columns(const TuningSpec& spec) {
  std::vector<std::string> cols;
  for (const auto& c : spec.controllers)
    for (const auto& g : c.tuned)
      if (std::find(cols.begin(), cols.end(), g.name) == cols.end()) cols.push_back(g.name);
  return cols;
}

std::string gain_values_yaml(const std::vector<double>& v) {
  if (v.size() == 1) return fmt_number(v[0]);
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt_number(v[i]);
  return s + "]";
}

// A word or number as a YAML scalar; anything else double-quoted (JSON escapes are valid YAML).
std::string scalar_yaml(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-');
  return plain ? s : Json(s).dump();
}

ControllerSpec tuned_spec(const TuningSpec& spec, const TuningResult& result, std::size_t c) {
  const ControllerTuning& t = result.controllers[c];
  return spec_with(spec.controllers[c], t.history[t.best].gains);
}

// tuned.yaml's block: `controller:` with type, gains and options.
std::string controller_block_yaml(const ControllerSpec& s) {
  std::vector<std::string> parts{"type: " + s.type, "preset: " + s.preset};
  if (s.type == "plugin") {
    parts.push_back("library: " + scalar_yaml(s.library));
    if (!s.name.empty()) parts.push_back("name: " + scalar_yaml(s.name));
  }
  auto map_of = [&](const std::string& key, const std::vector<std::string>& entries) {
    if (entries.empty()) return;
    std::string b = key + ":";
    for (const auto& e : entries) b += "\n    " + e;
    parts.push_back(b);
  };
  std::vector<std::string> gains, options;
  for (const auto& g : s.gains) gains.push_back(g.name + ": " + gain_values_yaml(g.values));
  for (const auto& o : s.options) options.push_back(o.name + ": " + scalar_yaml(o.value));
  map_of("gains", gains);
  map_of("options", options);
  std::string out = "controller:\n";
  for (const auto& p : parts) out += "  " + p + "\n";
  return out;
}

}  // namespace

std::string history_csv(const TuningSpec& spec, const TuningResult& result) {
  const std::vector<std::string> cols = gain_columns(spec);
  const bool pareto = spec.objective.form == ObjectiveForm::pareto;
  std::string out = pareto ? "controller,evaluation,objective,objective2" : "controller,evaluation,objective";
  for (const auto& g : cols) out += "," + g;
  out += "\n";
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const TuningController& tc = spec.controllers[c];
    for (std::size_t i = 0; i < result.controllers[c].history.size(); ++i) {
      const Evaluation& ev = result.controllers[c].history[i];
      out += fmt::format("{},{}", tc.name, i + 1);
      for (double f : ev.objectives) out += "," + fmt_number(f);
      for (const auto& g : cols) {
        out += ",";
        for (std::size_t k = 0; k < tc.tuned.size(); ++k)
          if (tc.tuned[k].name == g) out += fmt_number(ev.gains[k]);
      }
      out += "\n";
    }
  }
  return out;
}

std::string tuned_yaml(const TuningSpec& spec, const TuningResult& result, std::size_t c) {
  const ControllerTuning& t = result.controllers[c];
  const Evaluation& best = t.history[t.best];
  std::string objective;
  for (double f : best.objectives) objective += (objective.empty() ? "" : ", ") + fmt_number(f);
  return fmt::format(
      "# mrm-ftc tune {}: {}, evaluation {} of {} ({}), objective {} over {} training episodes ({} diverged)\n{}",
      spec.file, spec.controllers[c].name, t.best + 1, t.history.size(), spec.algorithm.name, objective,
      spec.training_episodes(), best.diverged, controller_block_yaml(tuned_spec(spec, result, c)));
}

std::string front_csv(const TuningSpec& spec, const TuningResult& result, std::size_t c) {
  const TuningController& tc = spec.controllers[c];
  std::string out = "evaluation,rmse,total_variation";
  for (const auto& g : tc.tuned) out += "," + g.name;
  out += "\n";
  for (std::size_t i : result.controllers[c].front) {
    const Evaluation& ev = result.controllers[c].history[i];
    out += fmt::format("{},{},{}", i + 1, fmt_number(ev.objectives[0]), fmt_number(ev.objectives[1]));
    for (double g : ev.gains) out += "," + fmt_number(g);
    out += "\n";
  }
  return out;
}

std::string tuning_json(const TuningSpec& spec, const TuningResult& result) {
  Json j;
  j["file"] = spec.file;
  j["algorithm"] = {
      {"name", spec.algorithm.name}, {"population", spec.algorithm.population}, {"generations", spec.generations()}};
  j["budget"] = spec.budget;
  j["seed"] = spec.seed;
  if (spec.held_out_front > 0) j["held_out_front"] = spec.held_out_front;
  j["objective"] = {{"form", spec.objective.form == ObjectiveForm::pareto ? "pareto" : "single"},
                    {"chattering_weight", spec.objective.chattering_weight},
                    {"rmse_cap", spec.objective.rmse_cap},
                    {"tv_cap", spec.objective.tv_cap}};
  Json classes = Json::array();
  for (const auto& t : spec.training) {
    const SimulationSettings sim = episode_scenario(t.spec, 0, 0).simulation;  // episode 1's
    classes.push_back({{"class", t.name},
                       {"campaign", t.spec.file},
                       {"episodes", t.spec.episode_count()},
                       {"seed", t.spec.seed},
                       {"duration_s", sim.duration},
                       {"control_period_s", sim.control_period}});
  }
  j["training"] = classes;
  Json cs = Json::object();
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const ControllerTuning& t = result.controllers[c];
    long invalid = 0;
    for (const auto& ev : t.history) invalid += ev.invalid;
    const Evaluation& best = t.history[t.best];
    Json gains = Json::object();
    for (std::size_t k = 0; k < best.gains.size(); ++k) gains[spec.controllers[c].tuned[k].name] = best.gains[k];
    Json ranges = Json::array();
    for (const auto& g : spec.controllers[c].tuned)
      ranges.push_back(
          {{"gain", g.name}, {"range", {g.lo, g.hi}}, {"scale", g.scale == TuningScale::log ? "log" : "linear"}});
    cs[spec.controllers[c].name] = {{"type", spec.controllers[c].spec.type},
                                    {"tuned", ranges},
                                    {"evaluations", t.history.size()},
                                    {"invalid_evaluations", invalid},
                                    {"best_evaluation", t.best + 1},
                                    {"best_objective", best.objectives},
                                    {"best_diverged_episodes", best.diverged},
                                    {"best_gains", gains},
                                    {"front_size", t.front.size()}};
    if (spec.held_out_front > 0) {
      Json rows = Json::array();  // 1-based rows of front.csv, as in the names NAME_fR
      for (std::size_t r : held_out_front_rows(spec, result, c)) rows.push_back(r + 1);
      cs[spec.controllers[c].name]["held_out_front_rows"] = rows;
    }
  }
  j["controllers"] = cs;
  // What made it (mrm/output/provenance.hpp): the files read, and each tuned controller resolved
  // (every gain per joint, every option) on the first training class's base scenario.
  Json p = provenance::program<Json>();
  std::vector<SourceDigest> files = spec.sources;
  for (const auto& t : spec.training) provenance::merge_sources(files, t.spec.sources);
  for (const auto& t : spec.held_out) provenance::merge_sources(files, t.spec.sources);
  p["sources"] = provenance::sources<Json>(files);
  Json tuned = Json::object();
  if (!spec.training.empty()) {
    const CampaignSpec& first = spec.training.front().spec;
    Scenario base = first.base_source ? first.base_source->load({}) : load_scenario_file(first.base);
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
      base.controller = tuned_spec(spec, result, c);
      tuned[spec.controllers[c].name + "_tuned"] = provenance::controller<Json>(resolved_controller(base));
    }
  }
  p["controllers"] = std::move(tuned);
  j["provenance"] = std::move(p);
  return j.dump(2) + "\n";
}

CampaignSpec held_out_campaign(const TuningSpec& spec, const TuningResult& result, std::size_t k) {
  CampaignSpec s = spec.held_out[k].spec;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    CampaignController e;
    e.name = spec.controllers[c].name + "_tuned";
    e.spec = tuned_spec(spec, result, c);
    e.block = true;
    e.where = e.spec.where;
    s.controllers.push_back(std::move(e));
  }
  return s;
}

std::vector<std::size_t> held_out_front_rows(const TuningSpec& spec, const TuningResult& result, std::size_t c) {
  const std::size_t size = result.controllers[c].front.size();
  const auto n = static_cast<std::size_t>(spec.held_out_front);
  std::vector<std::size_t> rows;
  if (n == 0 || size == 0) return rows;
  if (size <= n || n == 1) {
    for (std::size_t r = 0; r < std::min(size, n); ++r) rows.push_back(r);
    return rows;
  }
  for (std::size_t i = 0; i < n; ++i) {  // round(i (size - 1) / (n - 1)) in integers: distinct as n < size
    const std::size_t r = (2 * i * (size - 1) + (n - 1)) / (2 * (n - 1));
    if (rows.empty() || rows.back() != r) rows.push_back(r);
  }
  return rows;
}

CampaignSpec held_out_front_campaign(const TuningSpec& spec, const TuningResult& result, std::size_t k) {
  CampaignSpec s = spec.held_out[k].spec;
  s.controllers.clear();
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const ControllerTuning& t = result.controllers[c];
    for (std::size_t r : held_out_front_rows(spec, result, c)) {
      CampaignController e;
      e.name = spec.controllers[c].name + "_f" + std::to_string(r + 1);
      e.spec = spec_with(spec.controllers[c], t.history[t.front[r]].gains);
      e.block = true;
      e.where = e.spec.where;
      s.controllers.push_back(std::move(e));
    }
  }
  return s;
}

}  // namespace mrm
