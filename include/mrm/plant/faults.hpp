#pragma once
// The actuator faults the plant applies (paper Eq. 2 and beyond), as a scenario file gives them.
//
// One struct per fault type: `type` is its name in files, `keys` its file keys beside type,
// joint and at. A new fault is one struct here (added to FaultKind), its reader in
// src/io/scenario_file.cpp and what it does in the plant's actuate stage (src/plant/actuation.cpp).
#include <array>
#include <string>
#include <variant>

#include "mrm/core/source_location.hpp"

namespace mrm {

enum class FaultDomain { acceleration, torque };

// phi (rad/s^2, acceleration domain, Eq. 2) or a motor-side torque (N m) added, an expression.
struct AdditiveFault {
  static constexpr const char* type = "additive";
  static constexpr std::array keys{"domain", "expr"};
  FaultDomain domain = FaultDomain::acceleration;
  std::string expr;
};

// tau <- (1 - rho r(t)) tau, r = ramp_in(t, at, ramp): abrupt (ramp 0) or incipient.
struct LossOfEffectiveness {
  static constexpr const char* type = "loss_of_effectiveness";
  static constexpr std::array keys{"fraction", "ramp"};
  double fraction = 0.0;  // rho in [0, 1]
  double ramp = 0.0;      // s: the time the fault takes to reach its full size (0: at once)
};

// A motor-side torque b r(t) added, r = ramp_in(t, at, ramp): abrupt (ramp 0) or incipient.
struct BiasFault {
  static constexpr const char* type = "bias";
  static constexpr std::array keys{"torque", "ramp"};
  double torque = 0.0;  // N m, motor side
  double ramp = 0.0;    // s, as LossOfEffectiveness::ramp
};

// An incipient fault's share of its full size at time t >= at: min(1, (t - at) / ramp), a
// linear ramp from 0 at the onset to 1 at at + ramp; 1 from the onset on when ramp is 0.
inline double ramp_in(double t, double at, double ramp) noexcept {
  if (!(ramp > 0.0)) return 1.0;
  const double r = (t - at) / ramp;
  return r < 1.0 ? (r > 0.0 ? r : 0.0) : 1.0;
}

// New TRUE motor-side limits (a later one on the same joint replaces an earlier one).
struct TorqueLimitsFault {
  static constexpr const char* type = "torque_limits";
  static constexpr std::array keys{"limits"};
  double limit_min = 0.0;  // N m
  double limit_max = 0.0;
};

// The actuator applies no torque at all.
struct ActuatorFailure {
  static constexpr const char* type = "failure";
  static constexpr std::array<const char*, 0> keys{};
};

using FaultKind = std::variant<AdditiveFault, LossOfEffectiveness, BiasFault, TorqueLimitsFault, ActuatorFailure>;

struct FaultSpec {
  int joint = 0;    // 0-based here (1-based in files)
  double at = 0.0;  // s; active from the first integrator stage with time >= at
  FaultKind kind;
  SourceLocation where;
};

}  // namespace mrm
