#include "file_kind.hpp"

#include <algorithm>
#include <vector>

#include "document.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm::io {
namespace {

struct Kind {
  const char* what;  // as the loaders name it (parse_document's `what`)
  // Top-level keys that only this kind has (`controllers` and `seed` are shared, so not here).
  std::vector<std::string> own_keys;
  const char* run;  // how to use such a file; FILE is replaced by the path
};

const std::vector<Kind>& kinds() {
  static const std::vector<Kind> k{
      {"scenario file",
       {"robot", "parameters", "simulation", "initial_state", "reference", "disturbance", "faults", "sensors",
        "controller", "output"},
       "run `mrm-ftc simulate FILE --out DIR` (a campaign names it as its `base`)"},
      {"campaign file", {"base", "episodes", "vary", "grid"}, "run `mrm-ftc campaign FILE --out DIR`"},
      {"tuning file",
       {"training", "held_out", "budget", "algorithm", "objective"},
       "run `mrm-ftc tune FILE --out DIR`"},
      {"study file", {"tables", "scenarios", "published", "figures"}, "run `mrm-ftc reproduce --study FILE --out DIR`"},
      {"robot file",
       {"name", "gravity", "rotor_coupling", "modules", "urdf", "base_link", "tip_link", "motor", "friction", "joints",
        "use_urdf_dynamics", "use_urdf_effort", "balance_inertia"},
       "a scenario names it as its `robot`; `mrm-ftc export-mjcf FILE` prints it as MuJoCo MJCF"},
  };
  return k;
}

bool has_own_key(const Kind& kind, const DocNode& map) {
  for (const auto& entry : map.entries)
    if (entry.key && entry.key->is_scalar() &&
        std::find(kind.own_keys.begin(), kind.own_keys.end(), entry.key->text) != kind.own_keys.end())
      return true;
  return false;
}

}  // namespace

void check_file_kind(const Value& top, const std::string& what) {
  if (!top.is_map()) return;
  const auto& all = kinds();
  const auto expected = std::find_if(all.begin(), all.end(), [&](const Kind& k) { return what == k.what; });
  if (expected == all.end() || has_own_key(*expected, top.doc())) return;
  const Kind* other = nullptr;
  for (const Kind& k : all) {
    if (&k == &*expected || !has_own_key(k, top.doc())) continue;
    if (other) return;  // keys of two other kinds: let the loader's own message say what is wrong
    other = &k;
  }
  if (!other) return;
  std::string run = other->run;
  for (std::size_t at = run.find("FILE"); at != std::string::npos; at = run.find("FILE", at + top.file().size()))
    run.replace(at, 4, top.file());
  throw InputError(top.file(), 0, "", std::string("a ") + other->what + ", not a " + what + ": " + run);
}

}  // namespace mrm::io
