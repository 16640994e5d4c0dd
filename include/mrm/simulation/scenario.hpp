#pragma once
// Everything a scenario file says, parsed and checked, before anything is compiled or run.
// Expressions stay text here; the plant and the simulator compile them once (muParser).
#include <memory>
#include <string>
#include <vector>

#include "mrm/multibody/model.hpp"
#include "mrm/plant/disturbance.hpp"
#include "mrm/plant/expression.hpp"
#include "mrm/plant/faults.hpp"
#include "mrm/plant/integrator.hpp"
#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/plant_engine.hpp"
#include "mrm/simulation/reference.hpp"
#include "mrm/simulation/sensors.hpp"

namespace mrm {

struct SimulationSettings {
  double duration = 0.0;         // s, > 0
  double control_period = 1e-4;  // s, > 0; the controller runs once per period, zero-order hold
  Integrator integrator = Integrator::rk4;
  int substeps = 1;          // plant integration steps per control period, >= 1
  double max_speed = 1.0e3;  // rad/s; any |dq| beyond it (or a non-finite state) = diverged
  bool allow_long = false;   // a run of more than kLongRunSteps plant steps needs this set
};

// Bounds on a run's timing, checked when a scenario is loaded (docs/file_formats.md, simulation).
// The plant steps of a run are duration / control_period x substeps.
inline constexpr double kMinControlPeriod = 1e-6;  // s; the reference's difference grid has 1e-2 s / period samples
inline constexpr double kLongRunSteps = 1e8;       // more plant steps than this only with allow_long
inline constexpr double kMaxRunSteps = 1e12;       // never more: every step stays > 1e-12 of the run's end time

struct InitialState {
  bool given = false;      // false: the arm starts on the reference (or at rest at 0)
  std::vector<double> q;   // rad
  std::vector<double> dq;  // rad/s
};

struct OutputSettings {
  int every = 1;  // write one trajectory row every `every` control periods
};

// A file a load read, and the SHA-256 of its bytes (what `sha256sum` prints).
struct SourceDigest {
  std::string path;  // as the loader opened it (relative to the working directory, or absolute)
  std::string sha256;
};

struct Scenario {
  std::string file;          // the scenario file's path
  std::string robot_source;  // path of the robot file, or the shipped model's name
  // Every file the load read, by path: the scenario file (or the label of its text), its robot
  // file (a shipped model's too) and the URDF that names. Outputs record them (provenance).
  std::vector<SourceDigest> sources;
  Model model;
  // The engine that integrates the plant (plant: {engine: mujoco, mjcf: FILE}); null: ours.
  // With an engine, `model` holds what the modules map (names, motors, friction if ours,
  // gravity) but no links: the links are the engine's (plant_engine.hpp).
  std::shared_ptr<const PlantEngineModel> plant_engine;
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
