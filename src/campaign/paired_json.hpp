#pragma once
// What a campaign summary and a benchmark scorecard both write of a paired comparison
// (statistics.hpp): one implementation of the verdict and of the pair's JSON fields, so the two
// outputs cannot drift apart. Private to src/campaign.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "mrm/campaign/statistics.hpp"

namespace mrm::campaign_json {

using Json = nlohmann::ordered_json;

// A number, or null where it is not finite (JSON has no NaN or infinity).
inline Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// The verdict words for a pair of controllers named a and b: the Holm-adjusted sign test at
// kVerdictAlpha.
inline std::string verdict(const PairedComparison& p, const std::string& a, const std::string& b) {
  if (!(p.sign_p_holm < kVerdictAlpha)) return "no difference shown";
  return (p.a_wins > p.b_wins ? a : b) + " better";
}

// {a, b, a_wins, b_wins, ties, a_win_rate, sign_test_p, sign_test_p_holm, wilcoxon_n, wilcoxon_p,
// wilcoxon_p_holm, verdict}, in that order (callers may append their own fields).
inline Json pair_json(const PairedComparison& p, const std::string& a, const std::string& b) {
  return Json{{"a", a},
              {"b", b},
              {"a_wins", p.a_wins},
              {"b_wins", p.b_wins},
              {"ties", p.ties},
              {"a_win_rate", number(p.win_rate)},
              {"sign_test_p", number(p.sign_p)},
              {"sign_test_p_holm", number(p.sign_p_holm)},
              {"wilcoxon_n", p.wilcoxon_n},
              {"wilcoxon_p", number(p.wilcoxon_p)},
              {"wilcoxon_p_holm", number(p.wilcoxon_p_holm)},
              {"verdict", verdict(p, a, b)}};
}

}  // namespace mrm::campaign_json
