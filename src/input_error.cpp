#include "mrm/io/input_error.hpp"

namespace mrm {
namespace {
std::string format_input_error(const std::string& file, int line, const std::string& key, const std::string& expected) {
  std::string m;
  m.reserve(file.size() + key.size() + expected.size() + 32);
  m.append(file.empty() ? "<input>" : file.c_str());
  if (line > 0) m.append(":").append(std::to_string(line));
  m.append(": ");
  if (!key.empty()) m.append(key).append(": ");
  m.append(expected);
  return m;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string expected)
    : std::runtime_error(format_input_error(file, line, key, expected)),
      file_(std::move(file)), line_(line), key_(std::move(key)), expected_(std::move(expected)) {}

InputError::InputError(const SourceLocation& where, std::string expected)
    : InputError(where.file, where.line, where.key, std::move(expected)) {}

}  // namespace mrm
