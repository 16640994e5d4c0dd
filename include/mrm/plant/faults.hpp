#pragma once
// The faults a scenario file gives: the actuator faults the plant applies (paper Eq. 2 and
// beyond) and the sensor faults on a module's own signals, which only the controller sees.
//
// One struct per fault type: `type` is its name in files, `keys` its file keys beside type,
// joint and at. A new fault is one struct here (added to FaultKind), its reader in
// src/io/scenario_file.cpp and what it does in the plant's actuate stage (src/plant/actuation.cpp)
// or, for a sensor fault, in the simulator's sense stage (src/simulation/sensors.cpp).
#include <array>
#include <cmath>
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
  static constexpr std::array keys{"fraction", "ramp", "period", "duty"};
  double fraction = 0.0;  // rho in [0, 1]
  double ramp = 0.0;      // s: the time the fault takes to reach its full size (0: at once)
};

// A motor-side torque b r(t) added, r = ramp_in(t, at, ramp): abrupt (ramp 0) or incipient.
struct BiasFault {
  static constexpr const char* type = "bias";
  static constexpr std::array keys{"torque", "ramp", "period", "duty"};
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
  static constexpr std::array keys{"period", "duty"};
};

// Lock-in-place: from the first CONTROL INSTANT t_k >= at on, the applied motor-side torque is
// frozen at the value it has at t_k at this fault's place in the chain (after the saturation at
// the true limits and the faults listed before it, with the command u_k issued at t_k). Between
// the onset and that instant the torque passes unchanged. Faults listed after it still act on
// the frozen value, and the true limits still bound it. Only the simulator's actuate stage is a
// control instant (plant_actuate's control_instant); the integrator stages, ours or MuJoCo's,
// see the frozen value.
struct StuckActuator {
  static constexpr const char* type = "stuck";
  static constexpr std::array<const char*, 0> keys{};
};

// The module signal a sensor fault acts on: encoder angle (rad), velocity estimate (rad/s), or
// joint torque sensor (N m, joint side), as the `sensors.noise` keys name them.
enum class SensedSignal { q, dq, tau_s };

// Sensor faults: the reading the controller gets is changed; the plant and the metrics keep
// using the true value. Each acts at every sensor sample t_k >= at (the sense stage), on the
// reading as the sensor noise, the encoder counts and the sensor faults listed before it left it.

// reading += value (an encoder offset on q; a torque-sensor bias on tau_s).
struct SensorBias {
  static constexpr const char* type = "sensor_bias";
  static constexpr std::array keys{"signal", "value", "period", "duty"};
  SensedSignal signal = SensedSignal::tau_s;
  double value = 0.0;  // the signal's unit
};

// reading += rate (t_k - at): a drift growing linearly from the onset.
struct SensorDrift {
  static constexpr const char* type = "sensor_drift";
  static constexpr std::array keys{"signal", "rate"};
  SensedSignal signal = SensedSignal::tau_s;
  double rate = 0.0;  // the signal's unit per s
};

// reading *= gain: a gain (scale-factor) error, e.g. 0.8 reads 80 %.
struct SensorGain {
  static constexpr const char* type = "sensor_gain";
  static constexpr std::array keys{"signal", "gain", "period", "duty"};
  SensedSignal signal = SensedSignal::tau_s;
  double gain = 1.0;
};

// reading += std * N(0, 1): more noise, drawn from a stream seeded by sensors.seed and the
// fault's place in the list (the same scenario gives the same draws).
struct SensorNoise {
  static constexpr const char* type = "sensor_noise";
  static constexpr std::array keys{"signal", "std", "period", "duty"};
  SensedSignal signal = SensedSignal::tau_s;
  double std = 0.0;  // the signal's unit
};

// Dropout: the reading is held at its value at the first sensor sample t_k >= at (as this
// fault receives it) from then on.
struct SensorDropout {
  static constexpr const char* type = "sensor_dropout";
  static constexpr std::array keys{"signal"};
  SensedSignal signal = SensedSignal::tau_s;
};

// reading <- step round(reading / step): quantization to multiples of step (e.g. a coarse encoder).
struct SensorQuantization {
  static constexpr const char* type = "sensor_quantization";
  static constexpr std::array keys{"signal", "step"};
  SensedSignal signal = SensedSignal::q;
  double step = 0.0;  // the signal's unit, > 0
};

using FaultKind =
    std::variant<AdditiveFault, LossOfEffectiveness, BiasFault, TorqueLimitsFault, ActuatorFailure, StuckActuator,
                 SensorBias, SensorDrift, SensorGain, SensorNoise, SensorDropout, SensorQuantization>;

// True for the fault types that act on a sensor reading (not on the plant).
inline bool is_sensor_fault(const FaultKind& k) noexcept {
  return std::holds_alternative<SensorBias>(k) || std::holds_alternative<SensorDrift>(k) ||
         std::holds_alternative<SensorGain>(k) || std::holds_alternative<SensorNoise>(k) ||
         std::holds_alternative<SensorDropout>(k) || std::holds_alternative<SensorQuantization>(k);
}

struct FaultSpec {
  int joint = 0;    // 0-based here (1-based in files)
  double at = 0.0;  // s; active from the first integrator stage (or sensor sample) with time >= at
  FaultKind kind;
  SourceLocation where;
  // Intermittent (the types whose keys include period and duty): with period > 0 the fault is on
  // only in the first duty * period of each period from the onset, off in the rest.
  double period = 0.0;  // s; 0: not intermittent
  double duty = 1.0;    // in (0, 1)
};

// The tolerance, in periods, within which an intermittent fault's switching time counts as
// reached: with period 0.1 s and a 0.01 s control grid, t = 30 * 0.01 is a switch-on instant
// although (t - at) / period computes to 1.9999999999999996.
inline constexpr double kSwitchTolerance = 1e-9;

// Whether fault f acts at time t: t >= at and, if intermittent, in the on part of its period:
// with x = (t - at) / period and phase = x - floor(x + tol), on iff phase < duty - tol (on in
// [at + m period, at + (m + duty) period), m = 0, 1, ..., each end taken as reached within
// tol = kSwitchTolerance periods).
inline bool fault_active(const FaultSpec& f, double t) noexcept {
  if (!(t >= f.at)) return false;
  if (!(f.period > 0.0)) return true;
  const double x = (t - f.at) / f.period;
  const double phase = x - std::floor(x + kSwitchTolerance);
  return phase < f.duty - kSwitchTolerance;
}

}  // namespace mrm
