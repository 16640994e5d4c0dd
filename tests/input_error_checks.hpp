#pragma once
// Checks shared by the loader tests: an InputError names the file, line and key, says what was
// expected, and is one line starting with the file's name.
#include <gtest/gtest.h>

#include <string>

#include "mrm/io/input_error.hpp"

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

// `text` with the first occurrence of `from` replaced by `to` (a test failure if absent).
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

}  // namespace mrm::test_support
