#include "key_paths.hpp"

#include <cctype>
#include <memory>
#include <string>
#include <string_view>

namespace mrm::io {
namespace {

constexpr std::string_view kRobotPrefix = "robot.";

struct Step {
  std::string name;  // a map key, or empty for a list index
  std::size_t index = 0;
  bool is_index() const { return name.empty(); }
};

[[noreturn]] void fail_at(const ScenarioOverride& ov, const std::string& expected) {
  throw InputError(ov.where.file, ov.where.line, ov.where.key.empty() ? ov.path : ov.where.key, expected);
}

// "faults[0].at" -> faults, [0], at. Keys are non-empty and contain no '.', '[', ']' or space.
std::vector<Step> parse_path(const ScenarioOverride& ov, std::string_view path) {
  const std::string expected =
      "a key path like faults[0].at or controller.gains.k_switch (dotted keys, "
      "0-based list indices in brackets); got \"" +
      ov.path + "\"";
  std::vector<Step> steps;
  std::size_t i = 0;
  const auto key_char = [](char c) {
    return c != '.' && c != '[' && c != ']' && !std::isspace(static_cast<unsigned char>(c));
  };
  while (true) {
    std::size_t j = i;
    while (j < path.size() && key_char(path[j])) ++j;
    if (j == i) fail_at(ov, expected);
    steps.push_back(Step{std::string(path.substr(i, j - i))});
    i = j;
    while (i < path.size() && path[i] == '[') {
      std::size_t k = i + 1;
      while (k < path.size() && std::isdigit(static_cast<unsigned char>(path[k]))) ++k;
      if (k == i + 1 || k >= path.size() || path[k] != ']' || k - i - 1 > 9) fail_at(ov, expected);
      steps.push_back(Step{"", std::stoul(std::string(path.substr(i + 1, k - i - 1)))});
      i = k + 1;
    }
    if (i == path.size()) return steps;
    if (path[i] != '.') fail_at(ov, expected);
    ++i;
  }
}

std::string append(const std::string& key, const Step& s) {
  if (s.is_index()) return key + "[" + std::to_string(s.index) + "]";
  return key.empty() ? s.name : key + "." + s.name;
}

std::string kind(const DocNode& n) {
  if (n.is_map()) return "a map";
  if (n.is_list()) return "a list";
  return "the value " + n.text;
}

// The override's value as a node: a number as it is, text parsed as YAML (its first document).
DocPtr value_node(const ScenarioOverride& ov) {
  if (ov.number) return make_number(*ov.number, ov.yaml);
  try {
    const std::vector<DocPtr> docs = parse_yaml_stream(ov.yaml, ov.where.file).documents;
    return docs.empty() ? make_null() : docs.front();
  } catch (const InputError& e) {
    fail_at(ov, "a value in " + e.expected() + "; got \"" + ov.yaml + "\"");
  }
}

// The first entry of map `n` named `name`, or -1.
long find_entry(const DocNode& n, const std::string& name) {
  for (std::size_t i = 0; i < n.entries.size(); ++i)
    if (n.entries[i].key->is_scalar() && n.entries[i].key->text == name) return static_cast<long>(i);
  return -1;
}

struct Apply {
  const ScenarioOverride& ov;
  const std::vector<Step>& steps;
  const std::string& shown_prefix;
  const DocPtr& value;
  Pins& pins;

  // A copy of `cur` (the node at steps[0..k), whose own key is `key`) with the value put at
  // steps[k..]: only the nodes on the path are new, everything else is shared with the original.
  DocPtr at(const DocPtr& cur, std::size_t k, const std::string& key) const {
    const Step& s = steps[k];
    const bool last = k + 1 == steps.size();
    const std::string here = shown_prefix + (key.empty() ? std::string("the file's top level") : key);
    const std::string next = append(key, s);
    auto copy = std::make_shared<DocNode>(*cur);
    if (s.is_index()) {
      if (!cur->is_list())
        fail_at(ov, "a path whose [" + std::to_string(s.index) + "] indexes a list; " + here + " is " +
                        (cur->is_null() ? std::string("not given") : kind(*cur)));
      if (s.index >= cur->items.size())
        fail_at(ov, "an index of an existing element of the list " + here + " (0-based; it has " +
                        std::to_string(cur->items.size()) + "); got " + std::to_string(s.index));
      copy->items[s.index] = last ? value : at(cur->items[s.index], k + 1, next);
    } else {
      if (!cur->is_map() && !cur->is_null())
        fail_at(ov, "a path through maps; " + here + " is " + kind(*cur) +
                        (cur->is_list() ? " (index it: " + here + "[0])" : std::string()));
      if (cur->is_null()) {  // a map is made here (as yaml-cpp turns a null node into a map)
        copy->kind = DocNode::Kind::map;
        copy->tag.clear();
      }
      const long i = find_entry(*cur, s.name);
      DocPtr child;
      if (last) {
        child = value;
      } else {
        DocPtr existing = i >= 0 ? cur->entries[static_cast<std::size_t>(i)].value : nullptr;
        if (!existing || existing->is_null()) {
          if (steps[k + 1].is_index())
            fail_at(ov, "an index of an existing element of the list " + shown_prefix + next + "; it is not given");
          auto made = std::make_shared<DocNode>();
          made->kind = DocNode::Kind::map;
          existing = std::move(made);
          pins.push_back(Pin{next, SourceLocation{ov.where.file, ov.where.line, shown_prefix + next}});
        }
        child = at(existing, k + 1, next);
      }
      if (i >= 0)
        copy->entries[static_cast<std::size_t>(i)].value = std::move(child);
      else
        copy->entries.push_back(DocNode::Entry{make_scalar(s.name), std::move(child)});
    }
    return copy;
  }
};

// Applies one override to the document `root`: the new root, with the pins it makes added.
DocPtr apply(const DocPtr& root, const ScenarioOverride& ov, std::string_view path, const std::string& shown_prefix,
             Pins& pins) {
  const std::vector<Step> steps = parse_path(ov, path);
  const DocPtr value = value_node(ov);
  DocPtr out = Apply{ov, steps, shown_prefix, value, pins}.at(root, 0, "");
  std::string key;
  for (const Step& s : steps) key = append(key, s);
  pins.push_back(Pin{key, SourceLocation{ov.where.file, ov.where.line, ov.where.key.empty() ? ov.path : ov.where.key}});
  return out;
}

}  // namespace

Value apply_overrides(const Value& top, const std::vector<ScenarioOverride>& overrides, OverrideTarget target) {
  auto pins = std::make_shared<Pins>();
  DocPtr root = top.doc_ptr();
  for (const ScenarioOverride& ov : overrides) {
    const bool robot = std::string_view(ov.path).substr(0, kRobotPrefix.size()) == kRobotPrefix;
    if (robot != (target == OverrideTarget::robot_file)) continue;
    const std::string_view path = robot ? std::string_view(ov.path).substr(kRobotPrefix.size()) : ov.path;
    root = apply(root, ov, path, robot ? std::string(kRobotPrefix) : std::string(), *pins);
  }
  if (pins->empty()) return top;
  return Value(std::move(root), top.file(), top.key(), top.line(), std::move(pins));
}

}  // namespace mrm::io
