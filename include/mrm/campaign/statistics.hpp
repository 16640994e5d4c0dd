#pragma once
// The statistics of paired comparisons, written once: the exact sign test, the Wilcoxon
// signed-rank test and Holm's correction for a family of tests. The campaign summaries (and so
// the tuning's held-out summaries) use them; docs/campaigns.md says what each means.
#include <cmath>
#include <cstddef>
#include <vector>

#include "mrm/simulation/episode_metrics.hpp"

namespace mrm {

// The significance level of every verdict a summary words ("a better", "b better").
inline constexpr double kVerdictAlpha = 0.05;

// Exact two-sided sign test: the probability, with p = 1/2 per decided episode, of a split at
// least as uneven as `wins` against `losses` (ties left out by the caller). NaN when nothing was
// decided (wins + losses = 0).
double sign_test_p(long wins, long losses);

// Wilcoxon signed-rank test of the differences d (none zero): average ranks for ties of |d|,
// normal approximation with tie and continuity corrections; two-sided. NaN for no differences.
double wilcoxon_signed_rank_p(const std::vector<double>& d);

// Holm's step-down adjustment (Holm 1979) of one family of tests, which keeps the probability of
// any false "significant" in the family at most the level: with the m finite p-values sorted
// p_(1) <= ... <= p_(m), adjusted p_(i) = max over k <= i of min(1, (m - k + 1) p_(k)). Returned
// in the input order. A NaN (a test that could not be made) stays NaN and is not counted in m.
std::vector<double> holm_adjusted(const std::vector<double>& p);

// n, mean, median, p95 (linear interpolation between order statistics, numpy's default), cvar90
// (cvar_sorted at 0.9) and max of a sample (NaN but n = 0 for an empty one).
struct SampleStats {
  std::size_t n = 0;
  double mean = NAN, median = NAN, p95 = NAN, cvar90 = NAN, max = NAN;
};
SampleStats sample_stats(std::vector<double> x);

// The exact (Clopper-Pearson) 95 % confidence interval of a rate k/n (Boost.Math's binomial
// bounds); NaN for n = 0.
struct RateInterval {
  double rate = NAN, lo = NAN, hi = NAN;
};
RateInterval clopper_pearson_95(long n, long k);

// The paired comparison of two controllers on the same episodes (a[e] and b[e] ran episode e's
// draws), on the total RMSE: a wins an episode when it did not diverge and b diverged or had a
// larger rmse_total; both diverged or equal totals are ties (left out of both tests). Episodes
// whose inputs went non-finite for either (is_input_failure) are left out. Smoothness: the total
// variation of u summed over the joints, where neither diverged (equal totals tie).
struct PairedComparison {
  long a_wins = 0, b_wins = 0, ties = 0;
  double win_rate = NAN;                            // a_wins / (a_wins + b_wins)
  double sign_p = NAN;                              // two-sided exact sign test on the wins
  long wilcoxon_n = 0;                              // episodes where neither diverged and the totals differ
  double wilcoxon_p = NAN;                          // two-sided signed-rank test, normal approximation
  double sign_p_holm = NAN, wilcoxon_p_holm = NAN;  // Holm-adjusted over the family (holm_adjust_family)
  long a_smoother = 0, b_smoother = 0;
  double smooth_sign_p = NAN, smooth_sign_p_holm = NAN;
};
PairedComparison compare_paired(const std::vector<const EpisodeMetrics*>& a,
                                const std::vector<const EpisodeMetrics*>& b);

// Holm's adjustment over a family of comparisons: the sign tests are one family, the Wilcoxon
// tests another and the smoothness sign tests a third; sets each comparison's *_holm.
void holm_adjust_family(std::vector<PairedComparison*>& family);

}  // namespace mrm
