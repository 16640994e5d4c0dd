#pragma once
// What a controller's Gains struct declares about itself: its named per-joint gains (fields(),
// for readers of files and for tuning) and what check() / validate() found wrong. No file
// parsing here: the gain reader (mrm/simulation/gain_reader.hpp) fills Gains structs from a
// scenario. Gains are double everywhere (also for a law that computes in float, which converts
// them once at init(), gains_in_precision() below): the values a file, a tuning or the C
// interface (joint_controller.h) gives are the same for every target.
#include <cmath>
#include <limits>
#include <string>

namespace mrm {

// One named, scalar, per-joint gain of a Gains struct G.
template <class G>
struct GainField {
  const char* name;
  double G::*member;
  const char* unit;  // for messages and docs; "" when dimensionless
};

// What check() found wrong, without allocating (the firmware path): the gain to blame, what was
// expected, and for a relation between two gains (e.g. alpha1 > alpha2) the second one. All
// three point to string literals; gain == nullptr: the gains are valid.
struct GainCheck {
  const char* gain = nullptr;
  const char* expected = "";
  const char* other = "";
  explicit operator bool() const noexcept { return gain != nullptr; }
};

// What validate() found wrong: the same as GainCheck, as strings (the host's messages). When the
// problem is a relation between two gains, `other` names the second one; the error is reported
// at whichever of the two the scenario overrode.
struct GainProblem {
  std::string gain;  // empty: the gains are valid
  std::string expected;
  std::string other;
  explicit operator bool() const noexcept { return !gain.empty(); }
};

inline GainProblem to_problem(const GainCheck& c) {
  if (!c) return {};
  return {c.gain, c.expected, c.other};
}

// The gains of G as a law computing in Scalar sees them: every finite gain must stay finite and
// every nonzero gain nonzero after rounding to Scalar (a value valid in double, e.g. a rotor
// inertia of 1e-50 kg m^2, may be 0 in float). Empty for double. The first gain that does not is
// reported.
template <class Scalar, class G>
GainCheck gains_in_precision(const G& g) noexcept {
  if constexpr (sizeof(Scalar) < sizeof(double)) {
    for (const GainField<G>& f : G::fields()) {
      const double v = g.*f.member;
      const Scalar r = static_cast<Scalar>(v);
      if ((std::isfinite(v) && !std::isfinite(r)) || (v != 0.0 && r == Scalar(0)))
        return {f.name, "a value that single precision can represent (finite and nonzero after rounding to float)", ""};
    }
  }
  return {};
}

}  // namespace mrm
