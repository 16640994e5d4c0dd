#include "mrm/core/input_error.hpp"

#include <fmt/format.h>

#include "mrm/core/words.hpp"

namespace mrm {
namespace {
// The message is one line, but the user text it quotes (an expression, a key, a value) may hold
// line breaks or other control characters (found by fuzz_expression): they are shown escaped.
std::string one_line(const std::string& m) {
  std::string out;
  out.reserve(m.size());
  for (const char c : m) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}

std::string format_input_error(const std::string& file, int line, const std::string& key, const std::string& expected) {
  std::string m;
  m.reserve(file.size() + key.size() + expected.size() + 32);
  m.append(file.empty() ? "<input>" : file.c_str());
  if (line > 0) m.append(":").append(std::to_string(line));
  m.append(": ");
  if (!key.empty()) m.append(excerpt(key)).append(": ");  // a key is user text too (an unknown key)
  m.append(expected);
  return one_line(m);
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string expected)
    : std::runtime_error(format_input_error(file, line, key, expected)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      expected_(std::move(expected)) {}

InputError::InputError(const SourceLocation& where, std::string expected)
    : InputError(where.file, where.line, where.key, std::move(expected)) {}

}  // namespace mrm
