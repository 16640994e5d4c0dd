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

std::string kind(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "the value " + n.Scalar();
}

// Applies one override to the document `root`, adding the pins it makes.
void apply(YAML::Node root, const ScenarioOverride& ov, std::string_view path, const std::string& shown_prefix,
           Pins& pins) {
  const std::vector<Step> steps = parse_path(ov, path);
  YAML::Node value;
  try {
    value = YAML::Load(ov.yaml);
  } catch (const YAML::Exception& e) {
    fail_at(ov, "a value in valid YAML (" + e.msg + "); got \"" + ov.yaml + "\"");
  }
  YAML::Node cur = root;
  std::string key;  // the document's own key of `cur` ("" = the top)
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    const bool last = k + 1 == steps.size();
    const std::string here = shown_prefix + (key.empty() ? std::string("the file's top level") : key);
    const std::string next = append(key, s);
    if (s.is_index()) {
      if (!cur.IsSequence())
        fail_at(ov, "a path whose [" + std::to_string(s.index) + "] indexes a list; " + here + " is " +
                        (cur.IsNull() ? std::string("not given") : kind(cur)));
      if (s.index >= cur.size())
        fail_at(ov, "an index of an existing element of the list " + here + " (0-based; it has " +
                        std::to_string(cur.size()) + "); got " + std::to_string(s.index));
      if (last) {
        cur[s.index] = value;
      } else {
        YAML::Node child = cur[s.index];
        cur.reset(child);
      }
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        fail_at(ov, "a path through maps; " + here + " is " + kind(cur) +
                        (cur.IsSequence() ? " (index it: " + here + "[0])" : std::string()));
      const YAML::Node& view = cur;  // const lookup: does not add the key
      const YAML::Node existing = view[s.name];
      if (last) {
        cur[s.name] = value;
      } else {
        if (!existing.IsDefined() || existing.IsNull()) {
          if (steps[k + 1].is_index())
            fail_at(ov, "an index of an existing element of the list " + shown_prefix + next + "; it is not given");
          cur[s.name] = YAML::Node(YAML::NodeType::Map);
          pins.push_back(Pin{next, SourceLocation{ov.where.file, ov.where.line, shown_prefix + next}});
        }
        YAML::Node child = cur[s.name];
        cur.reset(child);
      }
    }
    key = next;
  }
  pins.push_back(Pin{key, SourceLocation{ov.where.file, ov.where.line, ov.where.key.empty() ? ov.path : ov.where.key}});
}

}  // namespace

Value apply_overrides(const Value& top, const std::vector<ScenarioOverride>& overrides, OverrideTarget target) {
  auto pins = std::make_shared<Pins>();
  for (const ScenarioOverride& ov : overrides) {
    const bool robot = std::string_view(ov.path).substr(0, kRobotPrefix.size()) == kRobotPrefix;
    if (robot != (target == OverrideTarget::robot_file)) continue;
    const std::string_view path = robot ? std::string_view(ov.path).substr(kRobotPrefix.size()) : ov.path;
    apply(top.node(), ov, path, robot ? std::string(kRobotPrefix) : std::string(), *pins);
  }
  if (pins->empty()) return top;
  return Value(top.node(), top.file(), top.key(), top.line(), std::move(pins));
}

}  // namespace mrm::io
