#include "mrm/core/words.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace mrm {
namespace {

// Optimal string alignment distance (insertions, deletions, substitutions and transpositions of
// neighbours count 1), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto low = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::optional<bool> bool_from_word(std::string_view word) {
  if (word.size() > 5) return std::nullopt;
  std::string low(word);
  std::transform(low.begin(), low.end(), low.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  constexpr std::array<std::string_view, 3> yes{"true", "yes", "on"}, no{"false", "no", "off"};
  if (std::find(yes.begin(), yes.end(), low) != yes.end()) return true;
  if (std::find(no.begin(), no.end(), low) != no.end()) return false;
  return std::nullopt;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  if (text.size() <= max_chars) return std::string(text);
  std::size_t cut = max_chars;
  // Back up over UTF-8 continuation bytes (10xxxxxx) to the start of a character.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "...";
}

std::string suggestion(std::string_view name, const std::vector<std::string>& allowed) {
  // The distance is at least the difference in length, so a word whose length differs by more
  // than the limit is never close: skipping it bounds the table to (limit + |a|) x |a| cells.
  const std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, name.size() / 3));
  std::string best;
  std::size_t best_d = 0;
  for (const auto& a : allowed) {
    if (std::max(name.size(), a.size()) - std::min(name.size(), a.size()) > limit) continue;
    const std::size_t d = edit_distance(name, a);
    if (best.empty() || d < best_d) {
      best = a;
      best_d = d;
    }
  }
  return (!best.empty() && best_d <= limit) ? best : std::string();
}

}  // namespace mrm
