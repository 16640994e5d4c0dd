#pragma once
// What a controller's Gains struct declares about itself: its named per-joint gains (fields(),
// for readers of files and for tuning) and what validate() found wrong. No file parsing here:
// the gain reader (mrm/simulation/gain_reader.hpp) fills Gains structs from a scenario.
#include <string>

namespace mrm {

// One named, scalar, per-joint gain of a Gains struct G.
template <class G>
struct GainField {
  const char* name;
  double G::*member;
  const char* unit;  // for messages and docs; "" when dimensionless
};

// What validate() found wrong: the gain to blame, and what was expected. When the problem is a
// relation between two gains (e.g. alpha1 > alpha2), `other` names the second one; the error
// is reported at whichever of the two the scenario overrode.
struct GainProblem {
  std::string gain;  // empty: the gains are valid
  std::string expected;
  std::string other;
  explicit operator bool() const noexcept { return !gain.empty(); }
};

}  // namespace mrm
