#include "mrm/controllers/gain_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace mrm {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("(none)") : out;
}

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

GainReader::GainReader(const ControllerSpec& spec, std::string controller_type, int dof)
    : spec_(spec), type_(std::move(controller_type)), dof_(dof) {
  // A name given twice is ambiguous (the scenario parser rejects duplicate keys already; this
  // guards specs built in code).
  for (std::size_t a = 0; a < spec_.gains.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (spec_.gains[a].name == spec_.gains[b].name)
        throw InputError(spec_.gains[a].where, "gain \"" + spec_.gains[a].name + "\" given twice");
  for (std::size_t a = 0; a < spec_.options.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (spec_.options[a].name == spec_.options[b].name)
        throw InputError(spec_.options[a].where, "option \"" + spec_.options[a].name + "\" given twice");
}

const GainEntry* GainReader::find_gain(const std::string& name) const noexcept {
  for (const auto& g : spec_.gains)
    if (g.name == name) return &g;
  return nullptr;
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

double GainReader::value_for(const GainEntry& entry, int joint) const noexcept {
  return entry.values.size() == 1 ? entry.values[0] : entry.values[static_cast<std::size_t>(joint)];
}

const OptionEntry* GainReader::take_option(const char* name) {
  known_options_.emplace_back(name);
  for (const auto& o : spec_.options)
    if (o.name == name) return &o;
  return nullptr;
}

bool GainReader::read_bool(const char* name, bool default_value) {
  const OptionEntry* o = take_option(name);
  if (!o) return default_value;
  const std::string v = lowercase(o->value);
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  throw InputError(o->where, "true or false (or yes/no, on/off); got \"" + o->value + "\"");
}

std::string GainReader::read_word(const char* name, std::initializer_list<const char*> allowed,
                                  const char* default_value) {
  const OptionEntry* o = take_option(name);
  if (!o) return default_value;
  std::string list;
  for (const char* a : allowed) {
    if (o->value == a) return o->value;
    list += (list.empty() ? "" : " | ") + std::string(a);
  }
  throw InputError(o->where, "one of " + list + "; got \"" + o->value + "\"");
}

void GainReader::reject_unknown() const {
  auto known = [](const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const auto& g : spec_.gains) {
    if (known(known_gains_, g.name)) continue;
    if (known(known_options_, g.name))
      throw InputError(g.where, "\"" + g.name + "\" is an option of " + type_ + ": put it under controller.options");
    throw InputError(g.where, "a gain of the " + type_ + " controller: one of " + join(known_gains_));
  }
  for (const auto& o : spec_.options) {
    if (known(known_options_, o.name)) continue;
    if (known(known_gains_, o.name))
      throw InputError(o.where, "\"" + o.name + "\" is a gain of " + type_ + ": put it under controller.gains");
    throw InputError(o.where, "an option of the " + type_ + " controller: one of " + join(known_options_));
  }
}

void GainReader::fail(const GainProblem& problem, int joint) const {
  const GainEntry* entry = find_gain(problem.gain);
  if (!entry && !problem.other.empty()) entry = find_gain(problem.other);
  if (entry) {
    // The entry's key already names the gain.
    std::string what = problem.expected;
    char got[64];
    std::snprintf(got, sizeof got, "%.17g", value_for(*entry, joint));
    what += std::string("; got ") + got;
    if (entry->values.size() > 1) what += " (joint " + std::to_string(joint + 1) + ")";
    throw InputError(entry->where, what);
  }
  throw InputError(spec_.where, "gain " + problem.gain + " of joint " + std::to_string(joint + 1) +
                                    " (default or model value): " + problem.expected);
}

void require_reference(const ControllerSpec& spec, bool has_reference) {
  if (!has_reference)
    throw InputError(spec.where, "the " + spec.type +
                                     " controller follows a reference: the scenario needs a `reference` section");
}

}  // namespace mrm
