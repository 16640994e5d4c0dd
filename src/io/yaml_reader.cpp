#include "yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "mrm/core/words.hpp"
#include "mrm/plant/expression.hpp"

namespace mrm::io {
namespace {

int mark_line(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

bool is_quoted(const YAML::Node& n) {
  // yaml-cpp: "?" = plain scalar (type left to the reader), "!" = quoted, or an explicit tag.
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

std::string child_key(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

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
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  const std::string text = excerpt(node_.Scalar());
  if (is_quoted(node_)) return "the quoted string \"" + text + "\"";
  return text;
}

void Value::fail(const std::string& expected) const { throw InputError(file_, line_, key_, expected); }

void Value::fail_got(const std::string& expected) const { fail(expected + "; got " + describe()); }

Value Value::element(std::size_t i) const {
  const YAML::Node n = node_[i];
  return child(n, key_ + "[" + std::to_string(i) + "]", mark_line(n));
}

Value Value::child(const YAML::Node& n, std::string key, int mark) const {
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

namespace {

// Walks a stream's documents without building them, to stop where yaml-cpp 0.7's LoadAll() never
// would: a token that cannot start a node (e.g. a file that is just ",") is not consumed, so the
// parser reports a null document at that token again and again, and LoadAll() collects them
// until memory runs out (yaml-cpp issue #1040, fixed upstream by PR #1319, not in Debian's 0.7).
// A null document at the same place as the one before is that token.
class StuckTokenGuard final : public YAML::EventHandler {
 public:
  explicit StuckTokenGuard(const std::string& file) : file_(file) {}
  void OnDocumentStart(const YAML::Mark&) override { node_seen_ = false; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override {
    if (!node_seen_ && last_null_root_ && last_null_root_->pos == m.pos)
      throw InputError(file_, m.line + 1, "", "valid YAML (a node; got a token that cannot start one)");
    if (!node_seen_) last_null_root_ = m;
    node_seen_ = true;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { node_seen_ = true; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {
    node_seen_ = true;
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node_seen_ = true;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node_seen_ = true;
  }
  void OnMapEnd() override {}

 private:
  const std::string& file_;
  bool node_seen_ = false;                    // the current document's root has been reported
  std::optional<YAML::Mark> last_null_root_;  // where the last null document's root was
};

}  // namespace

Value parse_document(const std::string& text, const std::string& file, const std::string& what,
                     const std::string& keys) {
  std::vector<YAML::Node> docs;
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StuckTokenGuard guard(file);
      while (parser.HandleNextDocument(guard)) {
      }
    }
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.is_null() ? 0 : e.mark.line + 1, "", "valid YAML (" + e.msg + ")");
  }
  if (docs.empty() || docs.front().IsNull())
    throw InputError(file, 0, "", "a " + what + " (a YAML map with keys " + keys + "); the file is empty");
  if (docs.size() > 1)
    throw InputError(file, mark_line(docs[1]), "",
                     "a single YAML document; found " + std::to_string(docs.size()) + " (remove the '---')");
  Value top(docs.front(), file, "", std::max(1, mark_line(docs.front())));
  if (!top.is_map()) top.fail_got("a " + what + ": a YAML map with keys " + keys);
  return top;
}

std::string read_text_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, 0, "", "an existing " + what + "; no such file");
  if (!fs::is_regular_file(st)) throw InputError(path, 0, "", "a " + what + "; this is not a regular file");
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
  for (auto it = self_.node().begin(); it != self_.node().end(); ++it) {
    const YAML::Node k = it->first;
    const YAML::Node val = it->second;
    const int key_line = std::max(1, mark_line(k));
    if (!k.IsScalar())
      throw InputError(self_.file(), key_line, self_.key(),
                       "key names that are words; got a key that is a " + std::string(k.IsMap()        ? "map"
                                                                                      : k.IsSequence() ? "list"
                                                                                                       : "null"));
    const std::string name = k.Scalar();
    const std::string key = child_key(self_.key(), name);
    const auto [seen, fresh] = index_.try_emplace(name, entries_.size());
    if (!fresh)
      throw InputError(self_.file(), key_line, key,
                       "each key once; already given on line " + std::to_string(entries_[seen->second].key_line));
    // Scalars report their own line; maps, lists and empty values the line of their key.
    const int line = (val.IsScalar() && mark_line(val) > 0) ? mark_line(val) : key_line;
    Value v = self_.child(val, key, line);
    const int at = v.pinned() ? v.line() : key_line;
    entries_.push_back(Entry{name, std::move(v), at});
  }
}

void Map::restrict_keys(const std::vector<std::string>& allowed, const std::string& context) const {
  for (const auto& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.name) != allowed.end()) continue;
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

double read_number(const Value& v, Range range, const std::string& unit) {
  const std::string expected = with_unit(range_text(range), unit);
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  if (is_quoted(v.node())) v.fail_got(expected + " (a number, not a quoted string)");
  std::string text = v.node().Scalar();
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf") v.fail_got(expected);
  std::string_view sv = text;
  if (sv.size() > 1 && sv.front() == '+' && sv[1] != '-') sv.remove_prefix(1);
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(sv.data(), sv.data() + sv.size(), x);
  if (ec != std::errc() || ptr != sv.data() + sv.size() || sv.empty() || !std::isfinite(x)) v.fail_got(expected);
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

namespace {
template <class Int>
bool parse_int(const Value& v, Int& out) {
  if (!v.is_scalar() || v.is_null() || is_quoted(v.node())) return false;
  std::string_view sv = v.node().Scalar();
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
  if (v.is_scalar() && !v.is_null() && !is_quoted(v.node()))
    if (const std::optional<bool> b = bool_from_word(v.node().Scalar())) return *b;
  v.fail_got("true or false (or yes/no, on/off)");
}

std::string read_string(const Value& v, const std::string& expected) {
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  return v.node().Scalar();
}

std::string read_choice(const Value& v, const std::vector<std::string>& choices) {
  const std::string expected = "one of: " + join(choices);
  if (!v.is_scalar() || v.is_null()) v.fail_got(expected);
  const std::string s = v.node().Scalar();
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
  const std::size_t size = v.node().size();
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

std::string read_expression(const Value& v, const std::vector<std::string>& variables,
                            const std::vector<NamedConstant>& constants) {
  const std::string text = read_string(v, "an expression (text, e.g. \"0.1*sin(2*t)\")");
  Expression compiled(text, variables, v.where(), constants);  // throws InputError at v when invalid
  (void)compiled;
  return text;
}

std::vector<std::string> read_expressions(const Value& v, int n, const std::vector<std::string>& variables,
                                          const std::string& expected, const std::vector<NamedConstant>& constants) {
  std::vector<std::string> out;
  for (const Value& e : read_list(v, n, expected)) out.push_back(read_expression(e, variables, constants));
  return out;
}

}  // namespace mrm::io
