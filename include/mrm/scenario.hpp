#pragma once
// Everything a scenario file says, parsed and checked, before anything is compiled or run.
// Expressions stay text here; the plant and the simulator compile them once (muParser).
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "mrm/model.hpp"

namespace mrm {

// Where a value came from, so that a later check (e.g. a controller gain) can still name it.
struct SourceLocation {
  std::string file;
  int line = 0;      // 1-based; 0 when unknown
  std::string key;   // dotted path, e.g. "controller.gains.lambda"
};

// A scenario's named parameter (`parameters:`): a constant every expression of the file may use.
struct NamedConstant {
  std::string name;
  double value = 0.0;
};

enum class Integrator { rk4, semi_implicit_euler };

struct SimulationSettings {
  double duration = 0.0;        // s, > 0
  double control_period = 1e-4; // s, > 0; the controller runs once per period, zero-order hold
  Integrator integrator = Integrator::rk4;
  int substeps = 1;             // plant integration steps per control period, >= 1
  double max_speed = 1.0e3;     // rad/s; any |dq| beyond it (or a non-finite state) = diverged
  bool allow_long = false;      // a run of more than kLongRunSteps plant steps needs this set
};

// Bounds on a run's timing, checked when a scenario is loaded (docs/file_formats.md, simulation).
// The plant steps of a run are duration / control_period x substeps.
inline constexpr double kMinControlPeriod = 1e-6;  // s; the reference's difference grid has 1e-2 s / period samples
inline constexpr double kLongRunSteps = 1e8;       // more plant steps than this only with allow_long
inline constexpr double kMaxRunSteps = 1e12;       // never more: every step stays > 1e-12 of the run's end time

struct InitialState {
  bool given = false;           // false: the arm starts on the reference (or at rest at 0)
  std::vector<double> q;        // rad
  std::vector<double> dq;       // rad/s
};

// Desired joint trajectory: one expression of t per joint; derivatives optional (computed when
// absent, see reference.hpp).
struct ReferenceSpec {
  bool given = false;
  std::vector<std::string> q, dq, ddq;
  SourceLocation where;
};

enum class DisturbanceSide { motor, joint };

// Per-joint disturbance torque d_i(t, theta, dtheta). side == motor: N m on the motor side, as
// paper Eq. (2) writes tau_id; side == joint: N m at the joint, divided by gamma on the motor side.
struct DisturbanceSpec {
  bool given = false;
  DisturbanceSide side = DisturbanceSide::motor;
  std::vector<std::string> torque;
  SourceLocation where;
};

// One struct per fault type: `type` is its name in files, `keys` its file keys beside type,
// joint and at. A new fault is one struct here (added to FaultKind), its reader in
// src/io/scenario_file.cpp and what it does in the plant's actuate stage (src/plant/actuation.cpp).
enum class FaultDomain { acceleration, torque };

// phi (rad/s^2, acceleration domain, Eq. 2) or a motor-side torque (N m) added, an expression.
struct AdditiveFault {
  static constexpr const char* type = "additive";
  static constexpr std::array keys{"domain", "expr"};
  FaultDomain domain = FaultDomain::acceleration;
  std::string expr;
};

// tau <- (1 - rho) tau.
struct LossOfEffectiveness {
  static constexpr const char* type = "loss_of_effectiveness";
  static constexpr std::array keys{"fraction"};
  double fraction = 0.0;  // rho in [0, 1]
};

// A constant motor-side torque added.
struct BiasFault {
  static constexpr const char* type = "bias";
  static constexpr std::array keys{"torque"};
  double torque = 0.0;  // N m, motor side
};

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
  int joint = 0;                 // 0-based here (1-based in files)
  double at = 0.0;               // s; active from the first integrator stage with time >= at
  FaultKind kind;
  SourceLocation where;
};

struct SensorSpec {
  double q_noise_std = 0.0;       // rad
  double dq_noise_std = 0.0;      // rad/s
  double tau_s_noise_std = 0.0;   // N m, joint side
  std::uint64_t seed = 0;
  long encoder_counts_per_rev = 0;  // joint-side counts per revolution; 0 = no quantization
};

// One controller gain as written in `controller.gains`: a scalar (all joints) or one per joint.
struct GainEntry {
  std::string name;
  std::vector<double> values;
  SourceLocation where;
};

// One boolean or word option in `controller.options` (ablation switches, variants).
struct OptionEntry {
  std::string name;
  std::string value;
  SourceLocation where;
};

// Where a controller's gains start before `gains` overrides them (docs/file_formats.md, controller):
// default = the engineered defaults (each Gains struct's default-constructed values), paper = the
// paper's literal values (each Gains struct's paper()).
inline constexpr const char* kControllerPresets[] = {"default", "paper"};

struct ControllerSpec {
  std::string type;                    // open_loop, nn_itsmc, pid_smc, nftsmc, pd_jtf, computed_torque
  std::string preset = "default";      // one of kControllerPresets
  std::vector<std::string> torque;     // open_loop: motor-side N m, one expression of t per joint
  std::vector<GainEntry> gains;
  std::vector<OptionEntry> options;
  SourceLocation where;
};

struct OutputSettings {
  int every = 1;                  // write one trajectory row every `every` control periods
};

struct Scenario {
  std::string file;               // the scenario file's path
  std::string robot_source;       // path of the robot file, or the shipped model's name
  Model model;
  std::vector<NamedConstant> parameters;  // in file order; compiled into every expression
  SimulationSettings simulation;
  InitialState initial_state;
  ReferenceSpec reference;
  DisturbanceSpec disturbance;
  std::vector<FaultSpec> faults;
  SensorSpec sensors;
  ControllerSpec controller;
  OutputSettings output;
};

}  // namespace mrm
