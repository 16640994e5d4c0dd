#pragma once
// What every fuzz target checks: bad input is rejected with mrm::InputError and nothing else.
// Any other exception escapes LLVMFuzzerTestOneInput, std::terminate aborts, and libFuzzer
// reports the input as a crash; so do sanitizer reports, timeouts (-timeout) and memory beyond
// -rss_limit_mb. See docs/fuzzing.md.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "mrm/core/input_error.hpp"

namespace mrm_fuzz {

// The charter's error message is ONE line ("FILE:LINE: KEY: EXPECTED[; got WHAT]").
inline void check_message(const mrm::InputError& e) {
  const char* what = e.what();
  if (*what == '\0' || std::strchr(what, '\n') != nullptr) {
    std::fprintf(stderr, "fuzz: an InputError message that is not one non-empty line:\n%s\n", what);
    std::abort();
  }
}

// Runs `load` on one input; an InputError is the expected rejection.
template <class Load>
void expect_only_input_errors(Load&& load) {
  try {
    load();
  } catch (const mrm::InputError& e) {
    check_message(e);
  }
}

inline std::string as_text(const unsigned char* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace mrm_fuzz
