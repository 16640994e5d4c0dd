#pragma once
// Reads a controller's gains and options from a ControllerSpec, the way every controller does:
//  - each gain has a default per joint (the controller's Gains struct); `controller.gains.NAME`
//    overrides it with one number for all joints or a list of exactly one number per joint;
//  - options (`controller.options.NAME`) are booleans (bool_from_word: true/false, yes/no,
//    on/off, as everywhere in the files) or words from a fixed list;
//  - a gain or option that the controller never asked for, a list of the wrong length, a
//    repeated name, a bad word, and a value that the Gains struct's validate() rejects are all
//    InputError at the offending entry's file, line and key.
// Used only while building a controller (it allocates and throws), never in update().
#include <array>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "mrm/controllers/gains.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/simulation/controller_spec.hpp"

namespace mrm {

class GainReader {
 public:
  // controller_type is used in messages only; dof is the number of joints. `record` (may be
  // null) receives every gain and option as resolved (ControllerContext::resolved).
  GainReader(const ControllerSpec& spec, std::string controller_type, int dof, ControllerSpec* record = nullptr);

  // Overrides the fields of per_joint (size dof, already holding the defaults) from the spec.
  template <class G, std::size_t N>
  void apply(const std::array<GainField<G>, N>& fields, std::vector<G>& per_joint) {
    for (const GainField<G>& f : fields) {
      const GainEntry* entry = take_gain(f.name);
      if (!entry) continue;
      for (int i = 0; i < dof_; ++i) per_joint[static_cast<std::size_t>(i)].*(f.member) = value_for(*entry, i);
    }
    if (!record_) return;
    for (const GainField<G>& f : fields) {
      GainEntry resolved{f.name, {}, spec_.where};
      for (const G& g : per_joint) resolved.values.push_back(g.*(f.member));
      record_->gains.push_back(std::move(resolved));
    }
  }

  // The same for gains known only at run time (a plugin's schema): per_joint[i][k] is joint i's
  // gain names[k], already holding its default.
  void apply_named(const std::vector<std::string>& names, std::vector<std::vector<double>>& per_joint);

  // A boolean option (bool_from_word: true/false, yes/no, on/off, any case). Absent: default_value.
  bool read_bool(const char* name, bool default_value);
  // A word option that must be one of `allowed`. Absent: default_value.
  std::string read_word(const char* name, std::initializer_list<const char*> allowed, const char* default_value);

  // Throws InputError at the first gain or option entry that no apply()/read_*() asked for,
  // listing the names this controller knows.
  void reject_unknown() const;

  // Throws InputError for a validate() failure of joint `joint`'s gains (at the overriding
  // entry's location if the scenario set that gain, else at the controller's location).
  [[noreturn]] void fail(const GainProblem& problem, int joint) const;

  // Whether the scenario set this gain.
  bool overridden(const std::string& name) const noexcept { return find_gain(name) != nullptr; }

 private:
  const GainEntry* take_gain(const char* name);
  const GainEntry* find_gain(const std::string& name) const noexcept;
  const OptionEntry* take_option(const char* name);
  double value_for(const GainEntry& entry, int joint) const noexcept;
  void record_option(const char* name, const std::string& value);

  const ControllerSpec& spec_;
  std::string type_;
  int dof_;
  ControllerSpec* record_;
  std::vector<std::string> known_gains_, known_options_;
  // Name -> entry of spec_ (whose names the views point into): a map of n names is read in O(n).
  std::unordered_map<std::string_view, const GainEntry*> gain_by_name_;
  std::unordered_map<std::string_view, const OptionEntry*> option_by_name_;
};

// The gains a spec's preset starts from: G::paper() for `preset: paper`, else the engineered
// defaults G{} (the parser admits no other preset).
template <class G>
G preset_gains(const ControllerSpec& spec) {
  return spec.preset == "paper" ? G::paper() : G{};
}

// One Gains struct per joint, at the spec's preset, with each joint's nominal rotor inertia and
// gear ratio copied from ITS OWN module only (G needs members rotor_inertia and gear_ratio).
template <class G>
std::vector<G> preset_with_module_motor(const ControllerSpec& spec, const Model& model) {
  std::vector<G> gains(model.modules.size(), preset_gains<G>(spec));
  for (std::size_t i = 0; i < gains.size(); ++i) {
    gains[i].rotor_inertia = model.modules[i].rotor_inertia;
    gains[i].gear_ratio = model.modules[i].gear_ratio;
  }
  return gains;
}

// Every controller except open_loop follows a reference: reject a scenario without one.
void require_reference(const ControllerSpec& spec, bool has_reference);

}  // namespace mrm
