#pragma once
// The seam between the simulator's stages and the engine that integrates the plant. Without an
// engine (Scenario::plant_engine empty) the simulator steps our plant (mrm/plant/plant.hpp);
// with one, the engine integrates (MuJoCo: mrm/mujoco/mujoco_plant.hpp) while the simulator
// keeps every other stage: the controller, the sensors' noise and quantization, the record.
// The engine evaluates the same actuation chain (plant_actuate: saturation, faults,
// disturbance) into the same PlantData wherever it evaluates forces.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "mrm/plant/plant.hpp"

namespace mrm {

// One episode's engine: its own state and workspace. After construction nothing here allocates,
// throws, locks or prints.
class PlantEngine {
 public:
  virtual ~PlantEngine() = default;
  // Back to the engine's initial state, with the mapped joints at x (t = 0).
  virtual void reset(const PlantState& x) noexcept = 0;
  // Every stage at (t, x) with the motor-side command u held, without advancing: fills pd's
  // actuation outputs (tau_sat, tau, phi, d), friction, ddq and tau_s (JOINT side).
  virtual PlantStatus forward(double t, const PlantState& x, const Eigen::VectorXd& u) noexcept = 0;
  // Advances from t by h with u held; x receives the mapped joints' new state.
  virtual PlantStatus step(PlantState& x, double t, double h, const Eigen::VectorXd& u) noexcept = 0;
};

// What a scenario's `plant:` block loaded (shared, immutable, by every episode of the scenario).
class PlantEngineModel {
 public:
  virtual ~PlantEngineModel() = default;
  virtual std::string name() const = 0;  // "mujoco"
  // A new episode's engine for the plant `pm` (its modules are the mapped joints, in order),
  // writing its evaluations into pd. Allocates; throws std::runtime_error when it cannot be made.
  virtual std::unique_ptr<PlantEngine> instantiate(const PlantModel& pm, PlantData& pd) const = 0;
};

}  // namespace mrm
