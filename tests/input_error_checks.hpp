#pragma once
// Checks shared by the loader tests: an InputError names the file, line and key, says what was
// expected, and is one line starting with the file's name.
#include <gtest/gtest.h>

#include <string>

#include "mrm/core/input_error.hpp"

namespace mrm::test_support {

inline void expect_input_error(const InputError& e, const std::string& file, int line, const std::string& key,
                               const std::string& word) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(e.expected().find(word), std::string::npos) << "'" << word << "' not in: " << e.what();
  // what() is "FILE:LINE: KEY: EXPECTED" on one line
  const std::string w = e.what();
  EXPECT_EQ(w.find('\n'), std::string::npos) << w;
  EXPECT_EQ(w.rfind(file, 0), 0u) << w;
}

// A message about a huge key or value: one short line (under 300 characters), with the user's
// text cut ("...") and `fragment` still in it.
inline void expect_short_message(const std::string& what, const std::string& fragment) {
  EXPECT_LT(what.size(), 300u) << what.substr(0, 400);
  EXPECT_NE(what.find("..."), std::string::npos) << what.substr(0, 400);
  EXPECT_NE(what.find(fragment), std::string::npos) << what.substr(0, 400);
}

// `text` with the first occurrence of `from` replaced by `to` (a test failure if absent).
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

}  // namespace mrm::test_support
