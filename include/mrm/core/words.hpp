#pragma once
// User text, read and quoted back the same way by every reader (robot and scenario files,
// controller options), so that the files and the messages follow one rule.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mrm {

// A boolean word: true/yes/on or false/no/off, in any case; anything else is nullopt.
std::optional<bool> bool_from_word(std::string_view word);

// User text (a value, a key, an expression) as a message shows it: text longer than max_chars
// is cut there and ends with "...", so that a 5 MB value or key cannot make a 5 MB message. The
// cut does not split a UTF-8 character.
inline constexpr std::size_t kExcerptChars = 60;
std::string excerpt(std::string_view text, std::size_t max_chars = kExcerptChars);

// The word of `allowed` closest to `name` (edit distance, case-insensitive) if it is close
// enough to suggest ("did you mean"), else "". Words whose length differs from `name`'s by more
// than the distance limit (at most 3) are skipped unread, so the work is bounded by the allowed
// words' lengths, whatever the length of `name`.
std::string suggestion(std::string_view name, const std::vector<std::string>& allowed);

}  // namespace mrm
