#include "yaml_reader.hpp"

#include "file_kind.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <system_error>
#include <unordered_set>

#include <fmt/format.h>

#include "mrm/core/words.hpp"
#include "mrm/plant/expression.hpp"

namespace mrm::io {
namespace {

int mark_line(const DocNode& n) { return n.line; }

bool is_quoted(const DocNode& n) { return n.quoted(); }

std::string child_key(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

}  // namespace

namespace {

std::string range_text(Range r) {
  switch (r) {
    case Range::any:
      return "a finite number";
    case Range::positive:
      return "a finite number > 0";
    case Range::non_negative:
      return "a finite number >= 0";
    case Range::unit_interval:
      return "a finite number in [0, 1]";
  }
  return "a finite number";
}

std::string with_unit(std::string text, const std::string& unit) {
  if (!unit.empty()) text += " (" + unit + ")";
  return text;
}

}  // namespace

std::string join(const std::vector<std::string>& words, const std::string& sep) {
  return fmt::format("{}", fmt::join(words, sep));
}

// ---------------------------------------------------------------------------------------------
// Value

std::string Value::describe() const {
  if (is_null()) return "nothing";
  if (node_->is_map()) return "a map";
  if (node_->is_list()) return "a list";
  std::string text = excerpt(node_->text);
  if (is_quoted(*node_)) return "the quoted string \"" + text + "\"";
  return text;
}

void Value::fail(const std::string& expected) const { throw InputError(file_, line_, key_, expected); }

void Value::fail_got(const std::string& expected) const { fail(expected + "; got " + describe()); }

Value Value::element(std::size_t i) const {
  const DocPtr& n = node_->items[i];
  return child(n, key_ + "[" + std::to_string(i) + "]", mark_line(*n));
}

Value Value::child(const DocPtr& n, std::string key, int mark) const {
  Value c(n, file_, std::move(key), mark > 0 ? mark : line_, pins_);
  if (pinned_) {
    c.line_ = line_;
    c.pinned_ = true;
  } else if (pins_) {
    for (const Pin& p : *pins_)
      if (p.path == c.key_) {
        c.file_ = p.where.file;
        c.line_ = p.where.line;
        c.key_ = p.where.key;
        c.pinned_ = true;
      }
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// Documents and files

Value parse_document(const std::string& text, const std::string& file, const std::string& what,
                     const std::string& keys) {
  const std::vector<DocPtr> docs = parse_yaml_stream(text, file).documents;
  if (docs.empty() || docs.front()->is_null())
    throw InputError(file, 0, "", "a " + what + " (a YAML map with keys " + keys + "); the file is empty");
  if (docs.size() > 1)
    throw InputError(file, mark_line(*docs[1]), "",
                     "a single YAML document; found " + std::to_string(docs.size()) + " (remove the '---')");
  Value top(docs.front(), file, "", std::max(1, mark_line(*docs.front())));
  // Not a map: the file is not one of ours, so none of its text is quoted (it may be any file the
  // user can read, e.g. a key or a password file named by mistake).
  if (!top.is_map())
    top.fail("a " + what + ": a YAML map with keys " + keys + "; got " +
             (top.is_null() || top.doc().is_map() || top.doc().is_list() ? top.describe()
                                                                         : std::string("text that is not a YAML map")) +
             ", so it is not a " + what);
  check_file_kind(top, what);  // a file of another kind is named for what it is
  return top;
}

std::string read_text_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, 0, "", "an existing " + what + "; no such file");
  if (!fs::is_regular_file(st)) throw InputError(path, 0, "", "a " + what + "; this is not a regular file");
  if (const std::uintmax_t size = fs::file_size(path, ec); !ec && size > max_bytes)
    throw InputError(path, 0, "",
                     "a " + what + " of at most " + std::to_string(max_bytes >> 20) + " MiB; it has " +
                         std::to_string(size) + " bytes");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  if (in) ss << in.rdbuf();
  if (!in || in.bad()) throw InputError(path, 0, "", "a readable " + what + "; cannot read it");
  return ss.str();
}

// ---------------------------------------------------------------------------------------------
// Map

Map::Map(const Value& v, const std::vector<std::string>& allowed, const std::string& what) : self_(v) {
  if (!v.is_map()) v.fail_got(what);
  read();
  restrict_keys(allowed);
}

Map::Map(const Value& v, const std::string& what) : self_(v) {
  if (!v.is_map()) v.fail_got(what);
  read();
}

void Map::read() {
  for (const DocNode::Entry& e : self_.doc().entries) {
    const DocNode& k = *e.key;
    const DocPtr& val = e.value;
    const int key_line = std::max(1, mark_line(k));
    if (!k.is_scalar())
      throw InputError(self_.file(), key_line, self_.key(),
                       "key names that are words; got a key that is a " + std::string(k.is_map()    ? "map"
                                                                                      : k.is_list() ? "list"
                                                                                                    : "null"));
    const std::string name = k.text;
    const std::string key = child_key(self_.key(), name);
    const auto [seen, fresh] = index_.try_emplace(name, entries_.size());
    if (!fresh)
      throw InputError(self_.file(), key_line, key,
                       "each key once; already given on line " + std::to_string(entries_[seen->second].key_line));
    // Scalars report their own line; maps, lists and empty values the line of their key.
    const int line = (val->is_scalar() && mark_line(*val) > 0) ? mark_line(*val) : key_line;
    Value v = self_.child(val, key, line);
    const int at = v.pinned() ? v.line() : key_line;
    entries_.push_back(Entry{name, std::move(v), at});
  }
}

void Map::restrict_keys(const std::vector<std::string>& allowed, const std::string& context) const {
  for (const auto& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.name) != allowed.end()) continue;
    // A key that is no word of any of our grammars (e.g. the first line of some other file
    // named by mistake, "root:*:19000:0:..." parsed as a key) is not shown.
    const bool word = std::all_of(e.name.begin(), e.name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' || c == '[' ||
             c == ']' || c == ' ';
    });
    if (!word)
      throw InputError(e.value.file(), e.key_line, self_.key(),
                       "keys that are words (letters, digits, _); this one is not (it is not shown), so this is "
                       "not such a file or the key is mistyped; expected one of: " +
                           join(allowed));
    std::string msg = context.empty() ? std::string("unknown key") : "not a key " + context;
    const std::string s = suggestion(e.name, allowed);
    if (!s.empty()) msg += " (did you mean \"" + s + "\"?)";
    msg += "; expected one of: " + join(allowed);
    throw InputError(e.value.file(), e.key_line, e.value.key(), msg);
  }
}

bool Map::has(std::string_view name) const { return index_.find(std::string(name)) != index_.end(); }

std::optional<Value> Map::get(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  if (it == index_.end()) return std::nullopt;
  return entries_[it->second].value;
}

SourceLocation Map::where_of(std::string_view name) const {
  return SourceLocation{self_.file(), self_.line(), child_key(self_.key(), name)};
}

Value Map::require(std::string_view name, const std::string& expected) const {
  if (auto v = get(name)) return *v;
  throw InputError(where_of(name), "missing; expected " + expected);
}

// ---------------------------------------------------------------------------------------------
// Scalars

namespace {
double checked_range(const Value& v, double x, Range range, const std::string& expected);
}  // namespace

double read_number(const Value& v, Range range, const std::string& unit) {
  const std::string expected = with_unit(range_text(range), unit);
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  if (is_quoted(v.doc())) v.fail_got(expected + " (a number, not a quoted string)");
  if (v.doc().has_number) {  // a typed value an override put (a campaign's draw): no text to read
    if (!std::isfinite(v.doc().number)) v.fail_got(expected);
    return checked_range(v, v.doc().number, range, expected);
  }
  const std::string& text = v.doc().text;
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf") v.fail_got(expected);
  std::string_view sv = text;
  if (sv.size() > 1 && sv.front() == '+' && sv[1] != '-') sv.remove_prefix(1);
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), x);
  if (ec != std::errc() || ptr != sv.data() + sv.size() || sv.empty() || !std::isfinite(x)) v.fail_got(expected);
  return checked_range(v, x, range, expected);
}

namespace {
double checked_range(const Value& v, double x, Range range, const std::string& expected) {
  bool ok = true;
  switch (range) {
    case Range::any:
      break;
    case Range::positive:
      ok = x > 0.0;
      break;
    case Range::non_negative:
      ok = x >= 0.0;
      break;
    case Range::unit_interval:
      ok = x >= 0.0 && x <= 1.0;
      break;
  }
  if (!ok) v.fail_got(expected);
  return x;
}
}  // namespace

namespace {
template <class Int>
bool parse_int(const Value& v, Int& out) {
  if (!v.is_scalar() || v.is_null() || is_quoted(v.doc())) return false;
  std::string_view sv = v.doc().text;
  if (sv.size() > 1 && sv.front() == '+' && sv[1] != '-') sv.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), out);
  return !sv.empty() && ec == std::errc() && ptr == sv.data() + sv.size();
}
}  // namespace

long long read_integer_in(const Value& v, long long min_value, long long max_value, const std::string& unit) {
  const std::string expected =
      with_unit("an integer from " + std::to_string(min_value) + " to " + std::to_string(max_value), unit);
  long long x = 0;
  if (!parse_int(v, x) || x < min_value || x > max_value) v.fail_got(expected);
  return x;
}

std::uint64_t read_unsigned(const Value& v) {
  const std::string expected = "a non-negative integer (at most 18446744073709551615)";
  unsigned long long x = 0;
  if (!parse_int(v, x)) v.fail_got(expected);
  return static_cast<std::uint64_t>(x);
}

bool read_bool(const Value& v) {
  if (v.is_scalar() && !v.is_null() && !is_quoted(v.doc()))
    if (const std::optional<bool> b = bool_from_word(v.doc().text)) return *b;
  v.fail_got("true or false (or yes/no, on/off)");
}

std::string read_path(const Value& v, const std::string& expected) {
  std::string s = read_string(v, expected);
  if (s.empty() || s.back() == '/') v.fail_got(expected + " (a file's path, not empty nor a directory)");
  return s;
}

std::string read_string(const Value& v, const std::string& expected) {
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  return v.doc().text;
}

std::string read_choice(const Value& v, const std::vector<std::string>& choices) {
  const std::string expected = "one of: " + join(choices);
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  std::string s = v.doc().text;
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    const std::string hint = suggestion(s, choices);
    v.fail_got(expected + (hint.empty() ? std::string() : " (did you mean \"" + hint + "\"?)"));
  }
  return s;
}

// ---------------------------------------------------------------------------------------------
// Lists

std::vector<Value> read_list(const Value& v, int n, const std::string& expected) {
  if (!v.is_list()) v.fail_got(expected);
  const std::size_t size = v.size();
  if (n >= 0 && size != static_cast<std::size_t>(n)) v.fail(expected + "; got a list of " + std::to_string(size));
  if (n < 0 && size == 0) v.fail(expected + "; got an empty list");
  std::vector<Value> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) out.push_back(v.element(i));
  return out;
}

std::vector<double> read_numbers(const Value& v, int n, Range range, const std::string& unit,
                                 const std::string& expected) {
  std::vector<double> out;
  for (const Value& e : read_list(v, n, expected)) out.push_back(read_number(e, range, unit));
  return out;
}

Eigen::Vector3d read_vector3(const Value& v, const std::string& unit, const std::string& expected) {
  const std::vector<double> x = read_numbers(v, 3, Range::any, unit, expected);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

namespace {

// Whether an expression compiles depends on its text and the names it may use, not on the
// constants' values: a campaign that draws a parameter loads the same expressions again and
// again with other values. The expressions that compiled are remembered by (text, variables,
// constant names), so each is compiled to check it once per process (the simulator compiles it
// again with the values). Only successes are kept: a failure is compiled each time, for its message.
class CompiledExpressions {
 public:
  bool known(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    return keys_.count(key) != 0;
  }
  void add(std::string key) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (keys_.size() >= kLimit) keys_.clear();  // a bound on memory, not on correctness
    keys_.insert(std::move(key));
  }

 private:
  static constexpr std::size_t kLimit = 1 << 14;
  std::mutex mutex_;
  std::unordered_set<std::string> keys_;
};

CompiledExpressions& compiled_expressions() {
  static CompiledExpressions memo;
  return memo;
}

std::string expression_key(const std::string& text, const std::vector<std::string>& variables,
                           const std::vector<NamedConstant>& constants) {
  std::string key = text;
  for (const std::string& v : variables) (key += '\0') += v;
  key += '\1';
  for (const NamedConstant& c : constants) (key += '\0') += c.name;
  return key;
}

}  // namespace

std::string read_expression(const Value& v, const std::vector<std::string>& variables,
                            const std::vector<NamedConstant>& constants) {
  std::string text = read_string(v, "an expression (text, e.g. \"0.1*sin(2*t)\")");
  std::string key = expression_key(text, variables, constants);
  if (compiled_expressions().known(key)) return text;
  Expression compiled(text, variables, v.where(), constants);  // throws InputError at v when invalid
  (void)compiled;
  compiled_expressions().add(std::move(key));
  return text;
}

std::vector<std::string> read_expressions(const Value& v, int n, const std::vector<std::string>& variables,
                                          const std::string& expected, const std::vector<NamedConstant>& constants) {
  std::vector<std::string> out;
  for (const Value& e : read_list(v, n, expected)) out.push_back(read_expression(e, variables, constants));
  return out;
}

}  // namespace mrm::io
