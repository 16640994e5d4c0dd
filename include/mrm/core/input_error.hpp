#pragma once
// Bad input is reported once, clearly, and stops the command with exit code 2 before any output
// exists. Thrown only while loading and building (never from a step or an update).
#include <stdexcept>
#include <string>

#include "mrm/core/source_location.hpp"

namespace mrm {

class InputError : public std::runtime_error {
 public:
  // what(): "FILE:LINE: KEY: EXPECTED" (LINE and KEY left out where unknown).
  InputError(std::string file, int line, std::string key, std::string expected);
  InputError(const SourceLocation& where, std::string expected);

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& expected() const noexcept { return expected_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string expected_;
};

}  // namespace mrm
