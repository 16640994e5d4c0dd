#include "mrm/simulation/gain_reader.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "mrm/core/words.hpp"

namespace mrm {
namespace {

// "a, b, c", or "(none)"
std::string name_list(const std::vector<std::string>& names) {
  return names.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace

GainReader::GainReader(const ControllerSpec& spec, std::string controller_type, int dof, ControllerSpec* record)
    : spec_(spec), type_(std::move(controller_type)), dof_(dof), record_(record) {
  if (record_) {
    *record_ = ControllerSpec{};
    record_->type = spec_.type;
    record_->preset = spec_.preset;
    record_->where = spec_.where;
  }
  // A name given twice is ambiguous (the scenario parser rejects duplicate keys already; this
  // guards specs built in code).
  for (const GainEntry& g : spec_.gains)
    if (!gain_by_name_.try_emplace(g.name, &g).second)
      throw InputError(g.where, "gain \"" + excerpt(g.name) + "\" given twice");
  for (const OptionEntry& o : spec_.options)
    if (!option_by_name_.try_emplace(o.name, &o).second)
      throw InputError(o.where, "option \"" + excerpt(o.name) + "\" given twice");
}

const GainEntry* GainReader::find_gain(const std::string& name) const noexcept {
  const auto it = gain_by_name_.find(name);
  return it == gain_by_name_.end() ? nullptr : it->second;
}

const GainEntry* GainReader::take_gain(const char* name) {
  known_gains_.emplace_back(name);
  const GainEntry* entry = find_gain(name);
  if (!entry) return nullptr;
  const std::size_t n = entry->values.size();
  if (n != 1 && n != static_cast<std::size_t>(dof_))
    throw InputError(entry->where, "a number (all joints) or a list of " + std::to_string(dof_) +
                                       " numbers (one per joint); got a list of " + std::to_string(n));
  for (double v : entry->values)
    if (std::isnan(v)) throw InputError(entry->where, "a number (got NaN)");
  return entry;
}

void GainReader::apply_named(const std::vector<std::string>& names, std::vector<std::vector<double>>& per_joint) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    const GainEntry* entry = take_gain(names[k].c_str());
    if (!entry) continue;
    for (int i = 0; i < dof_; ++i) per_joint[static_cast<std::size_t>(i)][k] = value_for(*entry, i);
  }
  if (!record_) return;
  for (std::size_t k = 0; k < names.size(); ++k) {
    GainEntry resolved{names[k], {}, spec_.where};
    for (const auto& g : per_joint) resolved.values.push_back(g[k]);
    record_->gains.push_back(std::move(resolved));
  }
}

double GainReader::value_for(const GainEntry& entry, int joint) const noexcept {
  return entry.values.size() == 1 ? entry.values[0] : entry.values[static_cast<std::size_t>(joint)];
}

const OptionEntry* GainReader::take_option(const char* name) {
  known_options_.emplace_back(name);
  const auto it = option_by_name_.find(name);
  return it == option_by_name_.end() ? nullptr : it->second;
}

void GainReader::record_option(const char* name, const std::string& value) {
  if (record_) record_->options.push_back(OptionEntry{name, value, spec_.where});
}

bool GainReader::read_bool(const char* name, bool default_value) {
  const OptionEntry* o = take_option(name);
  bool value = default_value;
  if (o) {
    const std::optional<bool> b = bool_from_word(o->value);
    if (!b) throw InputError(o->where, "true or false (or yes/no, on/off); got \"" + excerpt(o->value) + "\"");
    value = *b;
  }
  record_option(name, value ? "true" : "false");
  return value;
}

std::string GainReader::read_word(const char* name, std::initializer_list<const char*> allowed,
                                  const char* default_value) {
  const OptionEntry* o = take_option(name);
  if (!o) {
    record_option(name, default_value);
    return default_value;
  }
  for (const char* a : allowed)
    if (o->value == a) {
      record_option(name, o->value);
      return o->value;
    }
  throw InputError(o->where, fmt::format("one of {}; got \"{}\"", fmt::join(allowed, " | "), excerpt(o->value)));
}

void GainReader::reject_unknown() const {
  auto known = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const auto& g : spec_.gains) {
    if (known(known_gains_, g.name)) continue;
    if (known(known_options_, g.name))
      throw InputError(g.where, "\"" + g.name + "\" is an option of " + type_ + ": put it under controller.options");
    throw InputError(g.where, "a gain of the " + type_ + " controller: one of " + name_list(known_gains_));
  }
  for (const auto& o : spec_.options) {
    if (known(known_options_, o.name)) continue;
    if (known(known_gains_, o.name))
      throw InputError(o.where, "\"" + o.name + "\" is a gain of " + type_ + ": put it under controller.gains");
    throw InputError(o.where, "an option of the " + type_ + " controller: one of " + name_list(known_options_));
  }
}

void GainReader::fail(const GainProblem& problem, int joint) const {
  const GainEntry* entry = find_gain(problem.gain);
  if (!entry && !problem.other.empty()) entry = find_gain(problem.other);
  if (entry) {
    // The entry's key already names the gain.
    std::string what = fmt::format("{}; got {:.17g}", problem.expected, value_for(*entry, joint));
    if (entry->values.size() > 1) what += " (joint " + std::to_string(joint + 1) + ")";
    throw InputError(entry->where, what);
  }
  throw InputError(spec_.where, "gain " + problem.gain + " of joint " + std::to_string(joint + 1) +
                                    " (default or model value): " + problem.expected);
}

void require_reference(const ControllerSpec& spec, bool has_reference) {
  if (!has_reference)
    throw InputError(spec.where,
                     "the " + spec.type + " controller follows a reference: the scenario needs a `reference` section");
}

}  // namespace mrm
