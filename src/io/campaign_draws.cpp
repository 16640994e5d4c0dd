// Each episode's parameter values: grid coordinates from the episode index, random draws from a
// stream that depends on (seed, episode) alone. Only std::mt19937_64's output (specified by the
// standard) and the transforms below are used, never std::*_distribution (whose algorithms
// differ between standard libraries).
#include <fmt/core.h>

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <optional>
#include <random>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/core/words.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/io/scenario_file.hpp"

namespace mrm {
namespace {

// [0, 1) with 53 random bits: k * 2^-53.
double unit_closed_open(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }
// (0, 1): (k + 1/2) * 2^-53, for the normal quantile (never 0 or 1).
double unit_open(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

// An episode's value at one path: a number drawn (kept as the double, with its text for the
// tables) or a value of the campaign file (its YAML text).
struct Draw {
  std::string text;
  std::optional<double> number;
};

Draw number(double x) { return Draw{fmt_number(x), x}; }

// One draw of a vary axis from one 64-bit output of the episode's stream.
Draw draw(const CampaignAxis& axis, std::uint64_t bits) {
  switch (axis.kind) {
    case CampaignAxis::Kind::uniform: {
      const double u = unit_closed_open(bits);
      // b - a overflows only for ranges wider than the largest double (e.g. [-1e308, 1e308]);
      // those are drawn at half scale (a/2, b/2 exact), every other range as it always was.
      const double x = std::isfinite(axis.b - axis.a) ? axis.a + (axis.b - axis.a) * u
                                                      : 2.0 * (axis.a / 2.0 + (axis.b / 2.0 - axis.a / 2.0) * u);
      return number(std::clamp(x, axis.a, axis.b));
    }
    case CampaignAxis::Kind::log_uniform: {
      const double la = std::log(axis.a), lb = std::log(axis.b);
      return number(std::clamp(std::exp(la + (lb - la) * unit_closed_open(bits)), axis.a, axis.b));
    }
    case CampaignAxis::Kind::normal: {
      // Inverse-CDF sampling; truncation maps u onto [cdf(lo), cdf(hi)] (no rejection loop).
      const boost::math::normal_distribution<double> n(axis.a, axis.b);
      const double plo = std::isfinite(axis.lo) ? boost::math::cdf(n, axis.lo) : 0.0;
      const double phi = std::isfinite(axis.hi) ? boost::math::cdf(n, axis.hi) : 1.0;
      double p = plo + (phi - plo) * unit_open(bits);
      p = std::clamp(p, std::nextafter(0.0, 1.0), std::nextafter(1.0, 0.0));
      return number(std::clamp(boost::math::quantile(n, p), axis.lo, axis.hi));
    }
    case CampaignAxis::Kind::choice: {
      const auto k = static_cast<std::size_t>(unit_closed_open(bits) * static_cast<double>(axis.values.size()));
      return Draw{axis.values[std::min(k, axis.values.size() - 1)], std::nullopt};
    }
    case CampaignAxis::Kind::grid:
      break;
  }
  return {};
}

// Episode e's values: the grid point's, then one draw per vary path.
std::vector<Draw> episode_draws(const CampaignSpec& spec, long episode) {
  std::vector<Draw> values(spec.grid.size() + spec.vary.size());
  // Grid point: episode / episodes_per_point in mixed radix, the last grid path fastest.
  long point = episode / spec.episodes_per_point;
  for (std::size_t i = spec.grid.size(); i-- > 0;) {
    const long n = static_cast<long>(spec.grid[i].values.size());
    values[i] = Draw{spec.grid[i].values[static_cast<std::size_t>(point % n)], std::nullopt};
    point /= n;
  }
  // One 64-bit output per vary path, in file order.
  std::mt19937_64 stream(splitmix64(spec.seed ^ splitmix64(static_cast<std::uint64_t>(episode))));
  for (std::size_t i = 0; i < spec.vary.size(); ++i) values[spec.grid.size() + i] = draw(spec.vary[i], stream());
  return values;
}

}  // namespace

std::vector<std::string> episode_values(const CampaignSpec& spec, long episode) {
  std::vector<std::string> texts;
  for (Draw& d : episode_draws(spec, episode)) texts.push_back(std::move(d.text));
  return texts;
}

Scenario episode_scenario(const CampaignSpec& spec, long episode, std::size_t controller) {
  const std::vector<Draw> values = episode_draws(spec, episode);
  const CampaignController& entry = spec.controllers[controller];
  std::vector<ScenarioOverride> overrides;
  overrides.reserve(values.size() + 1);
  for (std::size_t i = 0; i < spec.grid.size(); ++i)
    overrides.push_back({spec.grid[i].path, values[i].text, spec.grid[i].where, values[i].number});
  for (std::size_t i = 0; i < spec.vary.size(); ++i) {
    const Draw& d = values[spec.grid.size() + i];
    overrides.push_back({spec.vary[i].path, d.text, spec.vary[i].where, d.number});
  }
  // A plain type edits the base's controller; a block replaces it whole after loading (so the
  // base's own controller block is never read as the entry's type).
  if (!entry.block) overrides.push_back({"controller.type", entry.spec.type, entry.where});
  try {
    // The base is read and parsed once per campaign (spec.base_source); a spec made in code
    // without one reads it here.
    Scenario sc = spec.base_source ? spec.base_source->load(overrides) : load_scenario_file(spec.base, overrides);
    if (entry.block) sc.controller = entry.spec;  // the whole block replaces the base's
    return sc;
  } catch (const InputError& e) {
    // Say which episode's draws the scenario could not take.
    std::string drawn;
    for (std::size_t i = 0; i < values.size(); ++i)
      drawn += (drawn.empty() ? "" : ", ") + excerpt(overrides[i].path) + " = " + excerpt(values[i].text);
    throw InputError(e.file(), e.line(), e.key(),
                     e.expected() + " (episode " + std::to_string(episode) + ", controller " + entry.name +
                         (drawn.empty() ? "" : ": " + drawn) + ")");
  }
}

}  // namespace mrm
