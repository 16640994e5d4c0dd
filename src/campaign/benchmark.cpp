// The fault-tolerance benchmark (mrm/campaign/benchmark.hpp, docs/benchmark.md): the submitted
// controller's runs, the reference rows, the paired comparisons and the scorecard.
#include "mrm/campaign/benchmark.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "mrm/campaign/statistics.hpp"
#include "mrm/core/build_info.hpp"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/output/output_transaction.hpp"
#include "mrm/output/provenance.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/run.hpp"
#include "paired_json.hpp"

namespace mrm {
namespace {

namespace fs = std::filesystem;
using Json = campaign_json::Json;
using campaign_json::number;
using campaign_json::verdict;

const SourceLocation kControllerArg{"command line", 0, "--controller"};

std::string g4(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("-");
}
std::string hex64(std::uint64_t x) { return fmt::format("{:016x}", x); }

// A path as the outputs show it: relative to the directory that holds the shipped benchmarks/ (the
// source tree, or PREFIX/share/mrm) when it is under it, so that the committed reference rows'
// provenance names benchmarks/..., models/... wherever they were made; as given otherwise.
std::string shown(const std::string& path) {
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(fs::path(benchmarks_dir()), ec).parent_path();
  const fs::path p = fs::weakly_canonical(fs::path(path), ec);
  if (ec || root.empty()) return path;
  const fs::path rel = p.lexically_relative(root);
  return rel.empty() || *rel.begin() == ".." ? path : rel.string();
}

std::vector<SourceDigest> shown(std::vector<SourceDigest> files) {
  for (auto& f : files) f.path = shown(f.path);
  return files;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// ---- measures over the joints ----
double joint_rss(const EpisodeMetrics& m, double JointStats::*f) {
  double s = 0.0;
  for (const JointStats& j : m.joints) s += (j.*f) * (j.*f);
  return std::sqrt(s);
}
double joint_max(const EpisodeMetrics& m, double JointStats::*f) {
  double x = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (const JointStats& j : m.joints)
    if (!std::isnan(j.*f)) {
      x = std::max(x, j.*f);
      any = true;
    }
  return any ? x : NAN;
}
double joint_sum(const EpisodeMetrics& m, double JointStats::*f) {
  double s = 0.0;
  for (const JointStats& j : m.joints) s += j.*f;
  return s;
}

// ---- CSV ----
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::string f;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        f += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        f += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(f));
      f.clear();
    } else {
      f += c;
    }
  }
  fields.push_back(std::move(f));
  return fields;
}

bool parse_double(const std::string& s, double& x) {
  if (s.empty()) {
    x = NAN;
    return true;
  }
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// ---- reading the committed provenance of the reference rows ----
std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Json read_json_file(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path, 0, "",
                     "the suite's reference provenance; there is no such file (write the reference rows: "
                     "scripts/benchmark_reference.sh BUILD_DIR)");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const Json::exception& e) {
    throw InputError(path, 0, "", std::string("a JSON file written by mrm-ftc benchmark --reference; ") + e.what());
  }
}

// The inputs an entry's reference rows depend on beyond the code: the campaign's fingerprint
// (its bytes, its base's and its robot file's), the episode count and the tuned files' digests.
Json entry_inputs(const BenchmarkEntry& e) {
  Json tuned = Json::array();
  for (const auto& t : e.tuned_sources) tuned.push_back(t.sha256);
  return Json{{"campaign_fingerprint", hex64(e.campaign.fingerprint)},
              {"episodes", e.campaign.episode_count()},
              {"seed", e.campaign.seed},
              {"tuned_sha256", tuned}};
}

// The reference controllers of an entry: the campaign's own, then the tuned ones.
CampaignSpec reference_spec(const BenchmarkEntry& e) {
  CampaignSpec spec = e.campaign;
  for (const auto& t : e.tuned) spec.controllers.push_back(t);
  return spec;
}

Json controllers_provenance(const CampaignSpec& spec) {
  Json c = Json::object();
  for (std::size_t k = 0; k < spec.controllers.size(); ++k) {
    Json one = provenance::controller<Json>(resolved_controller(episode_scenario(spec, 0, k)));
    one["named_by"] = shown(one["named_by"].get<std::string>());
    c[spec.controllers[k].name] = std::move(one);
  }
  return c;
}

CampaignResult run_entry(const CampaignSpec& spec, int workers, int lanes) {
  CampaignOptions options;
  options.workers = workers;
  options.lanes = lanes;
  options.validate = false;  // done before the output transaction
  return run_campaign(spec, options);
}

// ---- the scorecard ----
struct ControllerStats {
  std::string name;
  long episodes = 0, failed = 0, input_failed = 0, never_recovered = 0;
  RateInterval failure;
  std::vector<SampleStats> measures;  // benchmark_measures() order
};

ControllerStats controller_stats(const std::string& name, const std::vector<const EpisodeMetrics*>& rows) {
  ControllerStats s;
  s.name = name;
  const auto& ms = benchmark_measures();
  std::vector<std::vector<double>> x(ms.size());
  for (const EpisodeMetrics* m : rows) {
    if (is_input_failure(m->diverged_cause)) {
      ++s.input_failed;
      continue;
    }
    ++s.episodes;
    if (m->diverged) {
      ++s.failed;
      continue;
    }
    for (std::size_t k = 0; k < ms.size(); ++k) {
      const double v = ms[k].get(*m);
      if (std::isfinite(v)) x[k].push_back(v);
      if (std::string(ms[k].name) == "recovery_time_s" && std::isinf(v)) ++s.never_recovered;
    }
  }
  s.failure = clopper_pearson_95(s.episodes, s.failed);
  for (auto& v : x) s.measures.push_back(sample_stats(std::move(v)));
  return s;
}

Json stats_json(const SampleStats& s) {
  return Json{{"n", s.n},
              {"mean", number(s.mean)},
              {"median", number(s.median)},
              {"p95", number(s.p95)},
              {"cvar90", number(s.cvar90)},
              {"max", number(s.max)}};
}

Json controller_json(const ControllerStats& s) {
  Json j;
  j["episodes"] = s.episodes;
  j["failed"] = s.failed;
  j["failure_rate"] = number(s.failure.rate);
  j["failure_rate_ci95"] = {number(s.failure.lo), number(s.failure.hi)};
  if (s.input_failed > 0) j["input_non_finite"] = s.input_failed;
  j["never_recovered"] = s.never_recovered;
  Json m = Json::object();
  for (std::size_t k = 0; k < benchmark_measures().size(); ++k)
    m[benchmark_measures()[k].name] = stats_json(s.measures[k]);
  j["measures"] = std::move(m);
  return j;
}

struct EntryCard {
  const BenchmarkEntry* entry = nullptr;
  std::vector<ControllerStats> controllers;  // the submitted first, then the references
  std::vector<PairedComparison> pairs;       // the submitted against each reference, in order
};

// Index of a measure by name.
std::size_t measure_index(const char* name) {
  const auto& ms = benchmark_measures();
  for (std::size_t k = 0; k < ms.size(); ++k)
    if (std::string(ms[k].name) == name) return k;
  return 0;
}

std::string scorecard_md(const BenchmarkSuite& suite, const SubmittedController& sub,
                         const std::vector<EntryCard>& cards, std::size_t family_size) {
  const std::size_t rt = measure_index("rmse_total"), raf = measure_index("rmse_after_fault"),
                    pk = measure_index("peak_e_after_fault"), rec = measure_index("recovery_time_s"),
                    eff = measure_index("control_effort"), sat = measure_index("saturated_fraction"),
                    tv = measure_index("u_total_variation");
  std::string md = fmt::format(
      "# Benchmark scorecard: `{}` on the `{}` suite\n\n"
      "Submitted: {}. Suite: `{}`, {} entries (fault class x arm), classes {}. Generated by `mrm-ftc benchmark` "
      "{}; docs/benchmark.md says how to read every number.\n\n"
      "Every entry runs the submitted controller on the same drawn episodes (the same seed and draws) as the "
      "suite's committed reference rows of the shipped controllers, default gains and tuned (`_tuned`). "
      "**Paired comparison**: the submitted controller wins an episode when it did not diverge and the other "
      "diverged or had a larger total RMSE (both diverged, or equal: a tie); the exact two-sided **sign test** on "
      "the wins, and the **Wilcoxon signed-rank test** on the total-RMSE differences where neither diverged "
      "(normal approximation with tie and continuity corrections). Each entry is one campaign, and its {} comparisons "
      "(the submitted "
      "controller against each reference controller) are one family per test kind, corrected by **Holm's** "
      "step-down method as in a campaign summary; the verdict is the winner when the Holm-adjusted sign test p < "
      "{}, otherwise no difference is shown. The entries are not corrected for one another: across many entries "
      "an occasional verdict comes by chance.\n",
      sub.name, suite.name, sub.description, shown(suite.file), suite.entries.size(),
      fmt::format("{}", fmt::join(suite.classes(), ", ")), build_info().version, family_size, kVerdictAlpha);
  md +=
      "\n## Overview\n\n| class | arm | episodes | failed [95 % CI] | total RMSE mean (rad) | CVaR90 | better than | "
      "worse than | no difference |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const EntryCard& c : cards) {
    const ControllerStats& s = c.controllers[0];
    std::vector<std::string> better, worse, same;
    for (std::size_t k = 0; k < c.pairs.size(); ++k) {
      const std::string& ref = c.controllers[k + 1].name;
      const std::string v = verdict(c.pairs[k], s.name, ref);
      (v == s.name + " better" ? better : v == ref + " better" ? worse : same).push_back(ref);
    }
    auto list = [](const std::vector<std::string>& v) {
      return v.empty() ? std::string("-") : fmt::format("{}", fmt::join(v, ", "));
    };
    md += fmt::format("| {} | {} | {} | {}/{} [{}, {}] | {} | {} | {} | {} | {} |\n", c.entry->fault_class,
                      c.entry->arm, s.episodes, s.failed, s.episodes, g4(s.failure.lo), g4(s.failure.hi),
                      g4(s.measures[rt].mean), g4(s.measures[rt].cvar90), list(better), list(worse), list(same));
  }
  std::string current_class;
  for (const EntryCard& c : cards) {
    if (c.entry->fault_class != current_class) {
      current_class = c.entry->fault_class;
      md += fmt::format("\n## {}\n\n![{}](figures/{}.png)\n", current_class, current_class, current_class);
    }
    md += fmt::format(
        "\n### {} on {}\n\n`{}`: {} episodes, seed {}. Measures over the episodes that did not diverge (means; "
        "recovery: median, and the episodes that never recovered).\n\n"
        "| controller | failed [95 % CI] | total RMSE (rad) | median | CVaR90 | RMSE after fault | peak error "
        "after fault (rad) | recovery (s) | never | effort (N² m² s) | saturated | TV of u (N m) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n",
        c.entry->fault_class, c.entry->arm, shown(c.entry->campaign.file), c.entry->campaign.episode_count(),
        c.entry->campaign.seed);
    for (const ControllerStats& s : c.controllers) {
      const auto& m = s.measures;
      md += fmt::format("| {}{}{} | {}/{} [{}, {}] | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                        &s == &c.controllers[0] ? "**" : "", s.name, &s == &c.controllers[0] ? "**" : "", s.failed,
                        s.episodes, g4(s.failure.lo), g4(s.failure.hi), g4(m[rt].mean), g4(m[rt].median),
                        g4(m[rt].cvar90), g4(m[raf].mean), g4(m[pk].mean), g4(m[rec].median), s.never_recovered,
                        g4(m[eff].mean), g4(m[sat].mean), g4(m[tv].mean));
    }
    md += fmt::format(
        "\n| {} against | wins | losses | ties | sign test p | Holm | Wilcoxon p (n) | Holm | verdict |\n"
        "|---|---|---|---|---|---|---|---|---|\n",
        c.controllers[0].name);
    for (std::size_t k = 0; k < c.pairs.size(); ++k) {
      const PairedComparison& p = c.pairs[k];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} |\n", c.controllers[k + 1].name, p.a_wins,
                        p.b_wins, p.ties, g4(p.sign_p), g4(p.sign_p_holm), g4(p.wilcoxon_p), p.wilcoxon_n,
                        g4(p.wilcoxon_p_holm), verdict(p, c.controllers[0].name, c.controllers[k + 1].name));
    }
  }
  return md;
}

Json measures_json() {
  Json j = Json::array();
  for (const auto& m : benchmark_measures())
    j.push_back(Json{{"name", m.name}, {"unit", m.unit}, {"definition", m.definition}});
  return j;
}

// The suite's entries checked against the committed provenance of their reference rows.
void check_reference_inputs(const BenchmarkSuite& suite, const Json& ref, const std::string& ref_file) {
  const std::string regen = "regenerate the reference rows: scripts/benchmark_reference.sh BUILD_DIR";
  if (!ref.contains("entries") || !ref["entries"].is_object())
    throw InputError(ref_file, 0, "entries", "the reference provenance of mrm-ftc benchmark --reference");
  for (const BenchmarkEntry& e : suite.entries) {
    if (!ref["entries"].contains(e.id()))
      throw InputError(ref_file, 0, "entries." + e.id(),
                       "the reference rows of this entry of " + suite.file + "; " + regen);
    const Json& r = ref["entries"][e.id()];
    if (!r.contains("inputs") || r["inputs"] != entry_inputs(e))
      throw InputError(ref_file, 0, "entries." + e.id() + ".inputs",
                       "the inputs the reference rows were made from; the campaign file, its base or robot file, "
                       "the episode count or a tuned controller's file changed since (now " +
                           entry_inputs(e).dump() + "); " + regen);
  }
}

}  // namespace

const std::vector<BenchmarkMeasure>& benchmark_measures() {
  static const std::vector<BenchmarkMeasure> m{
      {"rmse_total", "rad", "root-sum-square over the joints of rmse{j} (RMS of the error vector's norm)",
       [](const EpisodeMetrics& x) { return x.rmse_total; }},
      {"rmse_after_fault", "rad", "root-sum-square over the joints of rmse_after_fault{j}",
       [](const EpisodeMetrics& x) { return joint_rss(x, &JointStats::rmse_after_fault); }},
      {"peak_e_after_fault", "rad", "max over the joints of peak_e_after_fault{j}",
       [](const EpisodeMetrics& x) { return joint_max(x, &JointStats::peak_error_after_fault); }},
      {"recovery_time_s", "s",
       "max over the joints of recovery_time_s{j} (the arm has recovered when its last joint has); inf: never",
       [](const EpisodeMetrics& x) { return joint_max(x, &JointStats::recovery_time); }},
      {"control_effort", "N^2 m^2 s (motor side)", "sum over the joints of control_effort{j}",
       [](const EpisodeMetrics& x) { return joint_sum(x, &JointStats::control_effort); }},
      {"saturated_fraction", "", "mean over the joints of saturated_fraction{j}",
       [](const EpisodeMetrics& x) {
         return x.joints.empty() ? NAN : joint_sum(x, &JointStats::saturated_fraction) / static_cast<double>(x.dof());
       }},
      {"u_total_variation", "N m (motor side)", "sum over the joints of u_total_variation{j}",
       [](const EpisodeMetrics& x) { return x.u_total_variation(); }},
  };
  return m;
}

SubmittedController submitted_controller(const std::string& spec) {
  SubmittedController s;
  const std::string expected =
      "a controller: a built-in type (" +
      [] {
        std::string t;
        for (const auto& c : controller_types())
          if (c != "open_loop" && c != "plugin") t += (t.empty() ? "" : ", ") + c;
        return t;
      }() +
      "), a plugin library (a path ending in .so) or a controller file (a .yaml, .yml or .json file with a "
      "controller: block)";
  std::error_code ec;
  if (ends_with(spec, ".so")) {
    if (!fs::is_regular_file(spec, ec)) throw InputError(kControllerArg, "a plugin library; there is no file " + spec);
    const std::string library = fs::absolute(spec).lexically_normal().string();
    std::string name = fs::path(spec).stem().string();
    if (name.rfind("lib", 0) == 0 && name.size() > 3) name = name.substr(3);
    s.name = name;
    s.description = "plugin " + library + " (its schema's default gains)";
    s.spec_for = [library, name](const Scenario&) {
      ControllerSpec c;
      c.type = "plugin";
      c.library = library;
      c.name = name;
      c.where = kControllerArg;
      c.library_where = kControllerArg;
      return c;
    };
    return s;
  }
  if (ends_with(spec, ".py") || spec.find(".py:") != std::string::npos)
    throw InputError(kControllerArg, expected +
                                         "; a Python controller class is submitted from the module: "
                                         "mrm_ftc.benchmark(Class, suite=..., out=...) (docs/benchmark.md); got \"" +
                                         spec + "\"");
  if (ends_with(spec, ".yaml") || ends_with(spec, ".yml") || ends_with(spec, ".json")) {
    if (!fs::is_regular_file(spec, ec)) throw InputError(kControllerArg, "a controller file; there is no file " + spec);
    s.name = fs::path(spec).stem().string();
    s.description = "the controller block of " + spec;
    s.spec_for = [spec](const Scenario& base) { return load_controller_file(spec, base.model.dof(), base.parameters); };
    return s;
  }
  const auto types = controller_types();
  if (spec == "open_loop" || spec == "plugin" || std::find(types.begin(), types.end(), spec) == types.end())
    throw InputError(kControllerArg, expected + "; got \"" + spec + "\"");
  s.name = spec;
  s.description = "built-in type " + spec + " (default gains)";
  s.spec_for = [spec](const Scenario&) {
    ControllerSpec c;
    c.type = spec;
    c.where = kControllerArg;
    return c;
  };
  return s;
}

// episodes.csv's bytes: its last column is diverged_cause (empty when the run did not diverge).
std::string reference_rows_csv(const CampaignSpec& spec, const CampaignResult& result) {
  return episodes_csv(spec, result);
}

ReferenceRows read_reference_rows(const std::string& file, const CampaignSpec& spec, int dof) {
  const std::string regen = "; regenerate the reference rows: scripts/benchmark_reference.sh BUILD_DIR";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(file, 0, "", "the reference rows of " + spec.file + "; there is no such file" + regen);
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> expected{"episode", "controller"};
  for (const auto& p : spec.parameter_columns()) expected.push_back(p);
  for (const auto& m : metric_columns(dof)) expected.push_back(m);
  expected.push_back("diverged_cause");
  if (!std::getline(in, line) || split_csv_line(line) != expected)
    throw InputError(file, 1, "",
                     "the header of reference rows for " + std::to_string(dof) + " joints and " + spec.file +
                         "'s parameters" + regen);
  ReferenceRows r;
  const std::size_t np = spec.parameter_columns().size(), nm = metric_columns(dof).size();
  const auto& table = metric_table();
  int line_no = 1;
  long last_episode = -1;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> f = split_csv_line(line);
    auto bad = [&](const std::string& what) { throw InputError(file, line_no, "", what + regen); };
    if (f.size() != expected.size()) bad(std::to_string(expected.size()) + " fields");
    char* end = nullptr;
    const long e = std::strtol(f[0].c_str(), &end, 10);
    if (f[0].empty() || *end != '\0' || e < 0 || e >= spec.episode_count())
      bad("an episode number below " + std::to_string(spec.episode_count()));
    if (e != last_episode) {
      if (e != last_episode + 1) bad("episode " + std::to_string(last_episode + 1) + " (the rows in episode order)");
      last_episode = e;
      values = episode_values(spec, e);
    }
    for (std::size_t k = 0; k < np; ++k)
      if (f[2 + k] != values[k])
        bad("episode " + std::to_string(e) + "'s drawn " + expected[2 + k] + " = " + values[k] +
            " (the campaign's draws); the row has " + f[2 + k]);
    std::size_t c = 0;
    while (c < r.controllers.size() && r.controllers[c] != f[1]) ++c;
    if (c == r.controllers.size()) {
      if (e != 0) bad("a controller of episode 0; got " + f[1]);
      r.controllers.push_back(f[1]);
      r.rows.emplace_back();
    }
    if (static_cast<long>(r.rows[c].size()) != e) bad("one row of " + f[1] + " per episode");
    std::vector<double> x(nm);
    for (std::size_t k = 0; k < nm; ++k)
      if (!parse_double(f[2 + np + k], x[k]))
        bad("a number in column " + expected[2 + np + k] + "; got " + f[2 + np + k]);
    EpisodeMetrics m;
    m.joints.resize(static_cast<std::size_t>(dof));
    std::size_t k = 0;
    for (int j = 0; j < dof; ++j)
      for (const MetricColumn& col : table)
        if (col.per_joint) col.set(m, j, x[k++]);
    for (const MetricColumn& col : table)
      if (!col.per_joint) col.set(m, 0, x[k++]);
    const std::string& cause = f.back();  // episodes.csv's: empty when the run did not diverge
    bool known = cause.empty();
    for (int i = 1; i < kDivergenceCauseCount && !known; ++i)
      if (cause == divergence_cause_name(static_cast<DivergenceCause>(i))) {
        m.diverged_cause = static_cast<DivergenceCause>(i);
        known = true;
      }
    if (!known) bad("a divergence cause (empty, controller_non_finite, ...); got " + cause);
    if ((m.diverged_cause != DivergenceCause::none) != m.diverged)
      bad("a divergence cause exactly when diverged is 1; got \"" + cause + "\"");
    r.rows[c].push_back(std::move(m));
  }
  for (std::size_t c = 0; c < r.controllers.size(); ++c)
    if (static_cast<long>(r.rows[c].size()) != spec.episode_count())
      throw InputError(file, line_no, "",
                       std::to_string(spec.episode_count()) + " episodes of " + r.controllers[c] + "; the file has " +
                           std::to_string(r.rows[c].size()) + regen);
  if (r.controllers.empty()) throw InputError(file, line_no, "", "reference rows" + regen);
  return r;
}

BenchmarkJobResult write_benchmark_reference(const BenchmarkJob& job, const BenchmarkHooks& hooks) {
  BenchmarkJobResult out;
  out.suite = load_benchmark_suite(job.suite);
  out.workers = job.workers > 0 ? job.workers : default_workers();
  if (job.lanes < 1 || job.lanes > kMaxLanes) throw std::invalid_argument("benchmark: lanes out of range");
  out.lanes = job.lanes;
  std::vector<CampaignSpec> specs;
  for (const auto& e : out.suite.entries) {
    specs.push_back(reference_spec(e));
    (void)validate_campaign(specs.back(), out.workers);
  }
  OutputTransaction dir(job.out_dir);
  Json ref;
  ref["suite"] = out.suite.name;
  ref["suite_file"] = shown(out.suite.file);
  ref["notes"] =
      "reference rows of mrm-ftc benchmark: every entry's campaign run with its own controllers (default "
      "gains) and the suite's tuned ones (NAME_tuned); CLASS_ARM.csv has episodes.csv's columns and "
      "diverged_cause; `inputs` is what mrm-ftc benchmark checks before reading them";
  Json entries = Json::object();
  std::vector<SourceDigest> sources = out.suite.sources;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const BenchmarkEntry& e = out.suite.entries[i];
    if (hooks.on_entry) hooks.on_entry(e, specs[i].episode_count() * static_cast<long>(specs[i].controllers.size()));
    const CampaignResult r = run_entry(specs[i], out.workers, out.lanes);
    dir.write_text(e.id() + ".csv", reference_rows_csv(specs[i], r));
    out.runs += static_cast<long>(r.rows.size());
    for (const auto& row : r.rows) out.diverged_runs += row.metrics.diverged;
    entries[e.id()] = Json{{"class", e.fault_class},
                           {"arm", e.arm},
                           {"campaign", shown(e.campaign.file)},
                           {"inputs", entry_inputs(e)},
                           {"controllers", controllers_provenance(specs[i])}};
    provenance::merge_sources(sources, specs[i].sources);
    if (specs[i].base_source) provenance::merge_sources(sources, specs[i].base_source->digests());
    provenance::merge_sources(sources, e.tuned_sources);
  }
  ref["entries"] = std::move(entries);
  Json p = provenance::program<Json>();
  // Committed and installed: the working directory as the other paths, relative to the tree (".").
  p["working_directory"] = shown(p["working_directory"].get<std::string>());
  p["sources"] = provenance::sources<Json>(shown(sources));
  p["workers"] = out.workers;
  p["lanes"] = out.lanes;
  ref["provenance"] = std::move(p);
  dir.write_text("reference.json", ref.dump(2) + "\n");
  dir.commit();
  return out;
}

BenchmarkJobResult run_benchmark(const BenchmarkJob& job, const SubmittedController& submitted,
                                 const BenchmarkHooks& hooks) {
  BenchmarkJobResult out;
  out.suite = load_benchmark_suite(job.suite);
  out.workers = job.workers > 0 ? job.workers : default_workers();
  if (job.lanes < 1 || job.lanes > kMaxLanes) throw std::invalid_argument("benchmark: lanes out of range");
  out.lanes = job.lanes;
  const BenchmarkSuite& suite = out.suite;
  const std::string ref_file = (fs::path(suite.reference_dir) / "reference.json").string();
  const Json ref = read_json_file(ref_file);
  check_reference_inputs(suite, ref, ref_file);

  // Everything is read and checked before DIR is touched: the reference rows, the submitted
  // controller built on every drawn episode of every entry.
  std::vector<ReferenceRows> refs;
  std::vector<SourceDigest> reference_files;  // the reference rows read and their provenance, with SHA-256
  std::vector<CampaignSpec> specs;
  std::vector<int> dofs;
  for (const BenchmarkEntry& e : suite.entries) {
    const int dof = e.campaign.base_source->load({}).model.dof();
    const std::string rows_file = (fs::path(suite.reference_dir) / (e.id() + ".csv")).string();
    refs.push_back(read_reference_rows(rows_file, e.campaign, dof));
    dofs.push_back(dof);
    reference_files.push_back(SourceDigest{rows_file, sha256_hex(read_bytes(rows_file))});
  }
  reference_files.push_back(SourceDigest{ref_file, sha256_hex(read_bytes(ref_file))});
  std::string name = submitted.name;
  for (bool clash = true; clash;) {
    clash = false;
    for (const auto& r : refs)
      for (const auto& c : r.controllers) clash = clash || c == name;
    if (clash) name += "_submitted";
  }
  out.submitted = name;
  for (const BenchmarkEntry& e : suite.entries) {
    CampaignSpec spec = e.campaign;
    const Scenario base = spec.base_source->load({});
    CampaignController c;
    c.name = name;
    c.spec = submitted.spec_for(base);
    c.block = true;
    c.where = c.spec.where;
    spec.controllers = {c};
    (void)validate_campaign(spec, out.workers);
    specs.push_back(std::move(spec));
  }

  OutputTransaction dir(job.out_dir);
  std::vector<EntryCard> cards;
  std::vector<std::vector<EpisodeMetrics>> sub_rows;
  Json per_arm_controller = Json::object();
  std::vector<SourceDigest> sources = suite.sources;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const BenchmarkEntry& e = suite.entries[i];
    if (hooks.on_entry) hooks.on_entry(e, specs[i].episode_count());
    CampaignResult r = run_entry(specs[i], out.workers, out.lanes);
    out.runs += static_cast<long>(r.rows.size());
    for (const auto& row : r.rows) out.diverged_runs += row.metrics.diverged;
    if (!per_arm_controller.contains(e.arm))
      per_arm_controller[e.arm] = provenance::controller<Json>(resolved_controller(episode_scenario(specs[i], 0, 0)));
    provenance::merge_sources(sources, specs[i].sources);

    // The episodes of every controller side by side: the submitted's, then the reference rows.
    CampaignResult all;
    all.controllers.push_back(name);
    for (const auto& c : refs[i].controllers) all.controllers.push_back(c);
    all.parameter_columns = r.parameter_columns;
    all.dof = r.dof;
    all.episodes = r.episodes;
    for (long ep = 0; ep < r.episodes; ++ep) {
      all.rows.push_back(EpisodeRow{ep, 0, r.rows[static_cast<std::size_t>(ep)].metrics});
      for (std::size_t c = 0; c < refs[i].controllers.size(); ++c)
        all.rows.push_back(EpisodeRow{ep, c + 1, refs[i].rows[c][static_cast<std::size_t>(ep)]});
    }
    dir.write_text("episodes/" + e.id() + ".csv", reference_rows_csv(specs[i], all));

    EntryCard card;
    card.entry = &e;
    const std::size_t nc = all.controllers.size();
    std::vector<std::vector<const EpisodeMetrics*>> by(nc);
    for (const auto& row : all.rows) by[row.controller].push_back(&row.metrics);
    for (std::size_t c = 0; c < nc; ++c) card.controllers.push_back(controller_stats(all.controllers[c], by[c]));
    for (std::size_t c = 1; c < nc; ++c) card.pairs.push_back(compare_paired(by[0], by[c]));
    cards.push_back(std::move(card));
  }
  // Each entry's comparisons (the submitted controller against every reference controller) are one
  // family per test kind, as a campaign summary's pairs are (the entry is one campaign).
  std::size_t family_size = 0;
  for (auto& c : cards) {
    std::vector<PairedComparison*> family;
    family.reserve(c.pairs.size());
    for (auto& p : c.pairs) family.push_back(&p);
    holm_adjust_family(family);
    family_size = std::max(family_size, family.size());
  }

  Json j;
  j["suite"] = suite.name;
  j["suite_file"] = shown(suite.file);
  j["submitted"] = Json{{"name", name}, {"description", submitted.description}, {"per_arm", per_arm_controller}};
  j["measures"] = measures_json();
  j["tests"] = fmt::format(
      "paired on the same episodes: the submitted controller wins an episode when it did not diverge and the other "
      "diverged or had a larger rmse_total (both diverged, or equal: a tie); sign_test_p: exact two-sided sign test "
      "on the wins; wilcoxon_p: Wilcoxon signed-rank test on the rmse_total differences where neither diverged "
      "(normal approximation, tie and continuity corrections); *_holm: Holm's step-down adjustment over the family "
      "of one entry's {} comparisons (the submitted controller against each reference controller; each "
      "test kind its own family, as in a campaign summary); verdict: the winner when sign_test_p_holm < {}",
      family_size, kVerdictAlpha);
  j["failure_rate"] = "diverged episodes / episodes (input failures left out), Clopper-Pearson exact 95 % interval";
  Json entries = Json::array();
  for (const EntryCard& c : cards) {
    Json je;
    je["id"] = c.entry->id();
    je["class"] = c.entry->fault_class;
    je["arm"] = c.entry->arm;
    je["campaign"] = shown(c.entry->campaign.file);
    je["episodes"] = c.entry->campaign.episode_count();
    je["seed"] = c.entry->campaign.seed;
    Json jc = Json::object();
    for (const ControllerStats& s : c.controllers) jc[s.name] = controller_json(s);
    je["controllers"] = std::move(jc);
    Json pairs = Json::array();
    for (std::size_t k = 0; k < c.pairs.size(); ++k)
      pairs.push_back(campaign_json::pair_json(c.pairs[k], name, c.controllers[k + 1].name));
    je["pairs"] = std::move(pairs);
    entries.push_back(std::move(je));
  }
  j["entries"] = std::move(entries);
  provenance::merge_sources(sources, reference_files);
  Json p = provenance::program<Json>();
  p["sources"] = provenance::sources<Json>(shown(sources));
  p["reference"] =
      Json{{"file", shown(ref_file)},
           {"version", ref.contains("provenance") ? ref["provenance"].value("version", "") : ""},
           {"revision", ref.contains("provenance") ? ref["provenance"].value("revision", "") : ""},
           {"controllers", "see " + shown(ref_file) + ": entries.CLASS_ARM.controllers (every gain per joint)"}};
  p["workers"] = out.workers;
  p["lanes"] = out.lanes;
  j["provenance"] = std::move(p);
  dir.write_text("scorecard.json", j.dump(2) + "\n");
  dir.write_text("scorecard.md",
                 scorecard_md(suite, SubmittedController{name, submitted.description, {}}, cards, family_size));
  out.figures_written = job.figures && run_figure_script("mrm-ftc benchmark", "plot_benchmark.py", dir.staging_dir());
  dir.commit();
  return out;
}

}  // namespace mrm
