// Paired-comparison statistics (mrm/campaign/statistics.hpp). Distributions come from Boost.Math.
#include "mrm/campaign/statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>

namespace mrm {

double sign_test_p(long wins, long losses) {
  const long decided = wins + losses;
  if (decided <= 0) return NAN;
  const boost::math::binomial_distribution<double> bin(static_cast<double>(decided), 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(bin, static_cast<double>(std::min(wins, losses))));
}

double wilcoxon_signed_rank_p(const std::vector<double>& d) {
  const std::size_t n = d.size();
  if (n == 0) return NAN;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  double w_plus = 0.0, tie_term = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double rank = (static_cast<double>(i + j) + 2.0) / 2.0;  // average of ranks i+1 .. j+1
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    for (std::size_t k = i; k <= j; ++k)
      if (d[order[k]] > 0) w_plus += rank;
    i = j + 1;
  }
  const double nn = static_cast<double>(n);
  const double mean = nn * (nn + 1.0) / 4.0;
  const double var = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - tie_term / 48.0;
  if (!(var > 0.0)) return 1.0;
  const double diff = w_plus - mean;
  const double z = (std::abs(diff) - 0.5) / std::sqrt(var);
  if (z <= 0.0) return 1.0;
  return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal_distribution<double>(), z)));
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isnan(p[i])) order.push_back(i);
  // Ties keep their input order (stable), so equal p-values get equal adjusted values anyway.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size(), NAN);
  const double m = static_cast<double>(order.size());
  double running = 0.0;  // the max over k <= i keeps the adjusted values in the raw ones' order
  for (std::size_t k = 0; k < order.size(); ++k) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(k)) * p[order[k]]));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

namespace {
// Linear interpolation between order statistics (numpy's default, "type 7").
double quantile_sorted(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}
}  // namespace

SampleStats sample_stats(std::vector<double> x) {
  SampleStats s;
  s.n = x.size();
  if (x.empty()) return s;
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  std::sort(x.begin(), x.end());
  s.median = quantile_sorted(x, 0.5);
  s.p95 = quantile_sorted(x, 0.95);
  s.cvar90 = cvar_sorted(x, 0.9);
  s.max = x.back();
  return s;
}

RateInterval clopper_pearson_95(long n, long k) {
  RateInterval r;
  if (n <= 0) return r;
  using B = boost::math::binomial_distribution<double>;
  const auto nn = static_cast<double>(n), kk = static_cast<double>(k);
  r.rate = kk / nn;
  r.lo = k == 0 ? 0.0 : B::find_lower_bound_on_p(nn, kk, 0.025);
  r.hi = k == n ? 1.0 : B::find_upper_bound_on_p(nn, kk, 0.025);
  return r;
}

PairedComparison compare_paired(const std::vector<const EpisodeMetrics*>& a,
                                const std::vector<const EpisodeMetrics*>& b) {
  PairedComparison p;
  std::vector<double> diffs;
  for (std::size_t e = 0; e < a.size() && e < b.size(); ++e) {
    const EpisodeMetrics& ra = *a[e];
    const EpisodeMetrics& rb = *b[e];
    // An episode whose inputs went non-finite for either says nothing about the controllers.
    if (is_input_failure(ra.diverged_cause) || is_input_failure(rb.diverged_cause)) continue;
    const bool da = ra.diverged, db = rb.diverged;
    const double ta = ra.rmse_total, tb = rb.rmse_total;
    // A run that diverged loses to one that did not; two that diverged, or equal (or NaN) errors, tie.
    const bool a_better = !da && (db || ta < tb);
    const bool b_better = !db && (da || tb < ta);
    if (a_better)
      ++p.a_wins;
    else if (b_better)
      ++p.b_wins;
    else
      ++p.ties;
    if (!da && !db && ta != tb) diffs.push_back(ta - tb);
    if (!da && !db) {
      const double va = ra.u_total_variation(), vb = rb.u_total_variation();
      p.a_smoother += va < vb;
      p.b_smoother += vb < va;
    }
  }
  p.smooth_sign_p = sign_test_p(p.a_smoother, p.b_smoother);
  const long decided = p.a_wins + p.b_wins;
  if (decided > 0) p.win_rate = static_cast<double>(p.a_wins) / static_cast<double>(decided);
  p.sign_p = sign_test_p(p.a_wins, p.b_wins);
  p.wilcoxon_n = static_cast<long>(diffs.size());
  p.wilcoxon_p = wilcoxon_signed_rank_p(diffs);
  return p;
}

void holm_adjust_family(std::vector<PairedComparison*>& family) {
  std::vector<double> sign, wilcoxon, smooth;
  for (const PairedComparison* p : family) {
    sign.push_back(p->sign_p);
    wilcoxon.push_back(p->wilcoxon_p);
    smooth.push_back(p->smooth_sign_p);
  }
  const std::vector<double> sign_holm = holm_adjusted(sign), wilcoxon_holm = holm_adjusted(wilcoxon),
                            smooth_holm = holm_adjusted(smooth);
  for (std::size_t i = 0; i < family.size(); ++i) {
    family[i]->sign_p_holm = sign_holm[i];
    family[i]->wilcoxon_p_holm = wilcoxon_holm[i];
    family[i]->smooth_sign_p_holm = smooth_holm[i];
  }
}

}  // namespace mrm
