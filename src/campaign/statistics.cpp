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

}  // namespace mrm
