#pragma once
// The statistics of paired comparisons, written once: the exact sign test, the Wilcoxon
// signed-rank test and Holm's correction for a family of tests. The campaign summaries (and so
// the tuning's held-out summaries) use them; docs/campaigns.md says what each means.
#include <vector>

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

}  // namespace mrm
