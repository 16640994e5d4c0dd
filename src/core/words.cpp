#include "mrm/core/words.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace mrm {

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

}  // namespace mrm
