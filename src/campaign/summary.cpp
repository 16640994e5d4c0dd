// A campaign's output texts: episodes.csv, summary.json and summary.md (docs/campaigns.md says
// what each statistic means). Distributions come from Boost.Math.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mrm/campaign/campaign.hpp"
#include "mrm/campaign/statistics.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/output/provenance.hpp"
#include "mrm/simulation/run.hpp"
#include "paired_json.hpp"

namespace mrm {
namespace {

using Json = campaign_json::Json;
using campaign_json::number;

// A metric's statistics (statistics.hpp) and the episodes whose value is +inf (recovery_time_s:
// never recovered), counted apart and not in n.
struct Stats : SampleStats {
  std::size_t never = 0;
};

struct Columns {
  std::vector<std::string> names;
  std::size_t diverged, diverged_at;
  explicit Columns(int dof) : names(metric_columns(dof)) {
    auto at = [&](const char* n) {
      return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    diverged = at("diverged");
    diverged_at = at("diverged_at_s");
  }
};

// Metric k of controller c over the episodes it applies to: diverged_at_s over the diverged
// episodes, every other metric over the episodes that did not diverge (finite values only).
Stats metric_stats(const CampaignResult& r, const Columns& cols, std::size_t c, std::size_t k) {
  std::vector<double> x;
  std::size_t never = 0;
  for (const auto& row : r.rows) {
    if (row.controller != c || is_input_failure(row.metrics.diverged_cause)) continue;
    const bool diverged = row.metrics.diverged;
    if (k == cols.diverged || (k == cols.diverged_at) != diverged) continue;
    const double v = metric_value(row.metrics, k);
    if (std::isfinite(v))
      x.push_back(v);
    else if (v == INFINITY)
      ++never;
  }
  Stats s;
  static_cast<SampleStats&>(s) = sample_stats(std::move(x));
  s.never = never;
  return s;
}

// The controller's divergences over the episodes whose inputs stayed finite: an episode whose
// reference or disturbance went non-finite (is_input_failure) is counted apart, in input_failed.
struct Divergence {
  long episodes = 0, diverged = 0, input_failed = 0;
  double rate = NAN, lo = NAN, hi = NAN;  // Clopper-Pearson 95 % interval
};

Divergence divergence(const CampaignResult& r, std::size_t c) {
  Divergence d;
  for (const auto& row : r.rows)
    if (row.controller == c) {
      if (is_input_failure(row.metrics.diverged_cause)) {
        ++d.input_failed;
        continue;
      }
      ++d.episodes;
      if (row.metrics.diverged) ++d.diverged;
    }
  const RateInterval ci = clopper_pearson_95(d.episodes, d.diverged);
  d.rate = ci.rate;
  d.lo = ci.lo;
  d.hi = ci.hi;
  return d;
}

// A pair of controllers (indices into the result's controllers) and their paired comparison.
struct Pair : PairedComparison {
  std::size_t a = 0, b = 0;
};

// The rows of controller c in episode order.
std::vector<const EpisodeMetrics*> rows_of(const CampaignResult& r, std::size_t c) {
  std::vector<const EpisodeMetrics*> rows;
  const std::size_t nc = r.controllers.size();
  for (long e = 0; e < r.episodes; ++e) rows.push_back(&r.rows[static_cast<std::size_t>(e) * nc + c].metrics);
  return rows;
}

// Every pair of controllers, in file order. The sign tests of all pairs are one family, the
// Wilcoxon tests another and the smoothness sign tests a third: each gets Holm's adjustment over
// its family.
std::vector<Pair> all_pairs(const CampaignResult& r) {
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < r.controllers.size(); ++a)
    for (std::size_t b = a + 1; b < r.controllers.size(); ++b) {
      Pair p;
      static_cast<PairedComparison&>(p) = compare_paired(rows_of(r, a), rows_of(r, b));
      p.a = a;
      p.b = b;
      pairs.push_back(p);
    }
  std::vector<PairedComparison*> family;
  family.reserve(pairs.size());
  for (Pair& p : pairs) family.push_back(&p);
  holm_adjust_family(family);
  return pairs;
}

// The verdict a summary words for a pair: the Holm-adjusted sign test at kVerdictAlpha.
std::string verdict(const Pair& p, const std::vector<std::string>& names) {
  return campaign_json::verdict(p, names[p.a], names[p.b]);
}

// A CSV field: NaN (not applicable) is empty; text with a comma or quote is quoted.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string g4(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("-"); }

}  // namespace

std::string episodes_csv(const CampaignSpec& spec, const CampaignResult& r) {
  std::string out = "episode,controller";
  for (const auto& p : r.parameter_columns) out += "," + csv_field(p);
  for (const auto& m : metric_columns(r.dof)) out += "," + m;
  out += ",diverged_cause\n";  // the cause's word (episode_metrics.hpp) when diverged, else empty
  std::vector<std::string> values;
  for (const auto& row : r.rows) {
    if (row.controller == 0) values = episode_values(spec, row.episode);
    out += std::to_string(row.episode);
    out += ',';
    out += r.controllers[row.controller];
    for (const auto& v : values) out += "," + csv_field(v);
    for (double x : metric_row(row.metrics)) {
      out += ',';
      if (!std::isnan(x)) out += fmt_number(x);
    }
    out += ',';
    if (row.metrics.diverged) out += divergence_cause_name(row.metrics.diverged_cause);
    out += '\n';
  }
  return out;
}

// What made the campaign (mrm/output/provenance.hpp): the files read and every controller as
// episode 1 resolved it (a grid or vary path under controller. changes it per episode; episodes.csv
// has the values).
Json campaign_provenance(const CampaignSpec& spec) {
  Json p = provenance::program<Json>();
  p["sources"] = provenance::sources<Json>(spec.sources);
  Json controllers = Json::object();
  if (spec.episode_count() > 0)
    for (std::size_t c = 0; c < spec.controllers.size(); ++c)
      controllers[spec.controllers[c].name] =
          provenance::controller<Json>(resolved_controller(episode_scenario(spec, 0, c)));
  p["controllers"] = std::move(controllers);
  p["controllers_note"] = "as episode 1 ran them; a grid or vary path under controller. changes them per episode";
  if (spec.episode_count() > 0) {
    const Scenario first = episode_scenario(spec, 0, 0);
    p["robot"] = provenance::robot<Json>(first.model);
    p["robot_note"] = std::string("as episode 1 resolved it; a vary or grid path under robot. changes it per episode") +
                      (first.plant_engine ? "; links, inertias and gravity are the MJCF's (sources)" : "");
  }
  return p;
}

std::string summary_json(const CampaignSpec& spec, const CampaignResult& r) {
  const Columns cols(r.dof);
  Json j;
  j["campaign"] = spec.file;
  j["base"] = spec.base;
  j["seed"] = spec.seed;
  j["episodes"] = r.episodes;
  j["dof"] = r.dof;
  j["controllers"] = r.controllers;
  j["parameters"] = r.parameter_columns;
  j["notes"] = {
      {"rmse_total", "root-sum-square over the joints of rmse{j} (rad)"},
      {"metrics",
       "over the episodes that did not diverge (diverged_at_s: over those that did); p95 by linear "
       "interpolation between order statistics; cvar90: the mean of the largest ceil(0.1 n) values; "
       "recovery_time_s: over the episodes that recovered; never: the episodes that did not (inf), not in n"},
      {"divergence_rate_ci95", "Clopper-Pearson exact 95 % interval"},
      {"pairs",
       "a wins an episode if it did not diverge and b diverged or had a larger rmse_total; ties (both "
       "diverged, or equal) are left out; sign test: exact two-sided binomial; Wilcoxon: signed-rank on "
       "rmse_total differences where neither diverged, normal approximation with tie and continuity "
       "corrections; a_smoother/b_smoother: episodes where neither diverged and a's (b's) total variation of u "
       "summed over the joints is the smaller, smoothness_sign_test_p their exact sign test; *_holm: Holm's "
       "step-down adjustment over the family of all pairs (the sign tests one family, the Wilcoxon tests "
       "another, the smoothness sign tests a third), the p-values to read when judging several pairs at once"},
      {"verdict", fmt::format("from sign_test_p_holm < {}: the pair's winner is better, otherwise no difference shown",
                              kVerdictAlpha)}};
  Json per = Json::object();
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    const Divergence d = divergence(r, c);
    Json jc;
    jc["episodes"] = d.episodes;
    jc["diverged"] = d.diverged;
    jc["divergence_rate"] = number(d.rate);
    jc["divergence_rate_ci95"] = {number(d.lo), number(d.hi)};
    // Only where there are some (a campaign whose inputs stayed finite writes what it always did).
    if (d.input_failed > 0) jc["input_non_finite"] = d.input_failed;
    Json m = Json::object();
    for (std::size_t k = 0; k < cols.names.size(); ++k) {
      if (k == cols.diverged) continue;
      const Stats s = metric_stats(r, cols, c, k);
      m[cols.names[k]] = {{"n", s.n},
                          {"never", s.never},
                          {"mean", number(s.mean)},
                          {"median", number(s.median)},
                          {"p95", number(s.p95)},
                          {"cvar90", number(s.cvar90)},
                          {"max", number(s.max)}};
    }
    jc["metrics"] = std::move(m);
    per[r.controllers[c]] = std::move(jc);
  }
  j["per_controller"] = std::move(per);
  Json pairs = Json::array();
  for (const Pair& p : all_pairs(r)) {
    Json jp = campaign_json::pair_json(p, r.controllers[p.a], r.controllers[p.b]);
    jp["a_smoother"] = p.a_smoother;
    jp["b_smoother"] = p.b_smoother;
    jp["smoothness_sign_test_p"] = number(p.smooth_sign_p);
    jp["smoothness_sign_test_p_holm"] = number(p.smooth_sign_p_holm);
    pairs.push_back(std::move(jp));
  }
  j["pairs"] = std::move(pairs);
  j["provenance"] = campaign_provenance(spec);
  return j.dump(2) + "\n";
}

std::string summary_md(const CampaignSpec& spec, const CampaignResult& r) {
  const Columns cols(r.dof);
  std::string md = fmt::format(
      "# Campaign `{}`\n\n{} episodes of `{}`, each run with {}; {} joints. Generated by `mrm-ftc campaign`; "
      "see docs/campaigns.md for what each number means.\n",
      spec.file, r.episodes, spec.base, fmt::format("{}", fmt::join(r.controllers, ", ")), r.dof);
  md += "\n## Divergence\n\n| controller | diverged | rate | 95 % CI (Clopper-Pearson) |\n|---|---|---|---|\n";
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    const Divergence d = divergence(r, c);
    md += fmt::format("| {} | {} / {} | {} | [{}, {}] |\n", r.controllers[c], d.diverged, d.episodes, g4(d.rate),
                      g4(d.lo), g4(d.hi));
  }
  std::string apart;
  for (std::size_t c = 0; c < r.controllers.size(); ++c)
    if (const Divergence d = divergence(r, c); d.input_failed > 0)
      apart += fmt::format("{}{}: {}", apart.empty() ? "" : ", ", r.controllers[c], d.input_failed);
  if (!apart.empty())
    md +=
        "\nEpisodes whose reference or disturbance went non-finite (not counted above, nor in any statistic "
        "below): " +
        apart + ".\n";
  const auto pairs = all_pairs(r);
  if (!pairs.empty()) {
    md += fmt::format(
        "\n## Paired comparisons on the total RMSE\n\n"
        "{} pairs: the sign tests are one family of {} tests and the Wilcoxon tests another, so each p-value has "
        "its Holm-adjusted value beside it (Holm's step-down correction over the family: read those when judging "
        "several pairs at once). The verdict: the winner is better when the adjusted sign test p < {}, otherwise "
        "no difference is shown.\n\n"
        "| a | b | a wins | b wins | ties | a's win rate | sign test p | Holm | Wilcoxon p (n) | Holm | verdict |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n",
        pairs.size(), pairs.size(), kVerdictAlpha);
    for (const Pair& p : pairs)
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} |\n", r.controllers[p.a],
                        r.controllers[p.b], p.a_wins, p.b_wins, p.ties, g4(p.win_rate), g4(p.sign_p), g4(p.sign_p_holm),
                        g4(p.wilcoxon_p), p.wilcoxon_n, g4(p.wilcoxon_p_holm), verdict(p, r.controllers));
  }
  for (std::size_t c = 0; c < r.controllers.size(); ++c) {
    md += fmt::format(
        "\n## {}\n\nOver the episodes that did not diverge (diverged_at_s: those that did); never: the episodes whose "
        "value is inf (recovery_time_s: not recovered by the end), not in n.\n\n"
        "| metric | n | never | mean | median | p95 | CVaR90 | max |\n|---|---|---|---|---|---|---|---|\n",
        r.controllers[c]);
    for (std::size_t k = 0; k < cols.names.size(); ++k) {
      if (k == cols.diverged) continue;
      const Stats s = metric_stats(r, cols, c, k);
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", cols.names[k], s.n, s.never, g4(s.mean),
                        g4(s.median), g4(s.p95), g4(s.cvar90), g4(s.max));
    }
  }
  return md;
}

}  // namespace mrm
