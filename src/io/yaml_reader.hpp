#pragma once
// Private helpers of the loaders: a YAML value (a node of an immutable document tree,
// document.hpp) together with where it is (file, 1-based line, dotted key), and strict readers
// that throw mrm::InputError with that location and what was expected. Not installed, not part
// of the library's interface.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "document.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm::io {

// A value that an override put (or a map it created) in the tree: it and everything under it
// are reported at `where` (the override's file and line; its key path replaces `path`).
struct Pin {
  std::string path;  // the key as this document's Values name it, e.g. "modules[2].link.mass"
  SourceLocation where;
};
using Pins = std::vector<Pin>;

// A YAML value and its location.
class Value {
 public:
  Value(DocPtr node, std::string file, std::string key, int line, std::shared_ptr<const Pins> pins = nullptr)
      : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)), line_(line), pins_(std::move(pins)) {}

  const DocNode& doc() const noexcept { return *node_; }
  const DocPtr& doc_ptr() const noexcept { return node_; }
  const std::shared_ptr<const Pins>& pins() const noexcept { return pins_; }
  const std::string& file() const noexcept { return file_; }
  const std::string& key() const noexcept { return key_; }
  int line() const noexcept { return line_; }
  SourceLocation where() const { return SourceLocation{file_, line_, key_}; }
  bool pinned() const noexcept { return pinned_; }

  bool is_null() const { return node_->is_null(); }
  bool is_map() const { return node_->is_map(); }
  bool is_list() const { return node_->is_list(); }
  bool is_scalar() const { return node_->is_scalar(); }
  // A list's length or a map's number of entries (0 otherwise).
  std::size_t size() const { return node_->size(); }
  // A scalar's text as written ("" for anything else).
  const std::string& scalar() const { return node_->text; }

  // What the value is, for messages: "nothing", "a map", "a list", "the string \"abc\"", "5".
  std::string describe() const;

  [[noreturn]] void fail(const std::string& expected) const;
  // "EXPECTED; got DESCRIPTION"
  [[noreturn]] void fail_got(const std::string& expected) const;

  // The i-th element of a list value.
  Value element(std::size_t i) const;
  // The value `n` under this one, named `key`, whose own mark is on `mark_line` (0: none). It is
  // located at the mark unless it (or this value) is pinned by an override.
  Value child(const DocPtr& n, std::string key, int mark_line) const;

 private:
  DocPtr node_;
  std::string file_;
  std::string key_;
  int line_;
  std::shared_ptr<const Pins> pins_;  // the document's overridden keys (null: none)
  bool pinned_ = false;               // this value is (under) an override: children keep its place
};

// Parses YAML text into its single document. Empty text, broken YAML, several documents or a
// top level that is not a map throw InputError. `what` names the file kind in messages
// ("robot file", "scenario file"); `keys` lists the top-level keys for the empty-file message.
Value parse_document(const std::string& text, const std::string& file, const std::string& what,
                     const std::string& keys);

// Reads a whole file; a missing, non-regular, unreadable or larger file throws InputError.
inline constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{64} << 20;  // 64 MiB
std::string read_text_file(const std::string& path, const std::string& what,
                           std::uintmax_t max_bytes = kMaxTextFileBytes);

// A map value whose keys are checked once: duplicate keys and keys not in `allowed` are errors
// (with a "did you mean" suggestion).
class Map {
 public:
  // `what` describes the map in the "not a map" message, e.g. "a map with keys mass, com, inertia".
  Map(const Value& v, const std::vector<std::string>& allowed, const std::string& what);
  // Checks only that v is a map without duplicate keys (any key names allowed: gains, options).
  Map(const Value& v, const std::string& what);

  // Keys not in `allowed` are errors; `context` is appended to the message (e.g. "for a bias fault").
  void restrict_keys(const std::vector<std::string>& allowed, const std::string& context = "") const;

  bool has(std::string_view name) const;
  std::optional<Value> get(std::string_view name) const;
  // Missing key -> InputError at this map's line, naming the missing key.
  Value require(std::string_view name, const std::string& expected) const;
  // The location a missing key would be reported at.
  SourceLocation where_of(std::string_view name) const;

  const Value& self() const noexcept { return self_; }
  struct Entry {
    std::string name;
    Value value;
    int key_line;
  };
  const std::vector<Entry>& entries() const noexcept { return entries_; }

 private:
  void read();
  Value self_;
  std::vector<Entry> entries_;                          // in file order
  std::unordered_map<std::string, std::size_t> index_;  // name -> entry: a map of n keys loads in O(n)
};

// ---- scalar readers (each throws InputError at the value's location) ----

enum class Range { any, positive, non_negative, unit_interval };

// A finite number (plain YAML scalar; quoted strings, .nan, .inf are errors). `unit` (may be
// empty) is shown in messages, e.g. "kg".
double read_number(const Value& v, Range range = Range::any, const std::string& unit = "");
// An integer in [min_value, max_value] (plain YAML scalar, no fraction or exponent).
long long read_integer_in(const Value& v, long long min_value, long long max_value, const std::string& unit = "");
// An integer from min_value up to the largest value of Int, the type of the field it goes into:
// nothing is cut to fit (read_integer<int>(v, 1) rejects 4294967297).
template <class Int>
Int read_integer(const Value& v, Int min_value, const std::string& unit = "") {
  static_assert(std::numeric_limits<Int>::max() <= std::numeric_limits<long long>::max());
  return static_cast<Int>(read_integer_in(v, min_value, std::numeric_limits<Int>::max(), unit));
}
std::uint64_t read_unsigned(const Value& v);
bool read_bool(const Value& v);
// Any non-null scalar, as written.
std::string read_string(const Value& v, const std::string& expected = "a string");
// A file path: a string that names a file (not empty, not ending in '/').
std::string read_path(const Value& v, const std::string& expected);
// One of `choices`.
std::string read_choice(const Value& v, const std::vector<std::string>& choices);

// ---- lists ----

// A list of exactly `n` elements (n < 0: any non-empty length). `expected` describes the list,
// e.g. "a list of 3 numbers [x, y, z] (m)".
std::vector<Value> read_list(const Value& v, int n, const std::string& expected);
std::vector<double> read_numbers(const Value& v, int n, Range range, const std::string& unit,
                                 const std::string& expected);
Eigen::Vector3d read_vector3(const Value& v, const std::string& unit, const std::string& expected);

// A list of n expressions, each compiled over `variables` and `constants` (the scenario's
// parameters) to validate it (error at the element's line). Returns the texts.
std::vector<std::string> read_expressions(const Value& v, int n, const std::vector<std::string>& variables,
                                          const std::string& expected,
                                          const std::vector<NamedConstant>& constants = {});
std::string read_expression(const Value& v, const std::vector<std::string>& variables,
                            const std::vector<NamedConstant>& constants = {});

// "a, b, c" (fmt::join, the one way the loaders list words)
std::string join(const std::vector<std::string>& words, const std::string& sep = ", ");

}  // namespace mrm::io
