#include "mrm/simulation/trajectory_columns.hpp"

namespace mrm {

TrajectoryColumns::TrajectoryColumns(const Simulator& sim) {
  const std::vector<std::string> diagnostic_names = sim.controller().diagnostic_names();
  diagnostics_ = static_cast<int>(diagnostic_names.size());
  for (const auto& name : diagnostic_names) with_upsilon_ = with_upsilon_ || name == "omega_hat";
  names_.push_back("t");
  for (int j = 1; j <= sim.dof(); ++j) {
    const std::string s = std::to_string(j);
    for (const char* c : {"q", "dq", "u", "tau", "tau_s", "d"}) names_.push_back(c + s);
    if (sim.has_reference())
      for (const char* c : {"q_ref", "dq_ref", "e"}) names_.push_back(c + s);
    for (const auto& name : diagnostic_names) names_.push_back(name + s);
    if (with_upsilon_) names_.push_back("upsilon" + s);
  }
}

void TrajectoryColumns::fill(const Simulator& sim, double* v) const noexcept {
  *v++ = sim.time();
  const PlantState& x = sim.state();
  const Model& model = sim.plant_model().model;
  for (int i = 0; i < sim.dof(); ++i) {
    *v++ = x.q[i];
    *v++ = x.dq[i];
    *v++ = sim.command()[i];
    *v++ = sim.applied_torque()[i];
    *v++ = sim.sensor_torque()[i];
    *v++ = sim.disturbance()[i];
    if (sim.has_reference()) {
      *v++ = sim.q_ref()[i];
      *v++ = sim.dq_ref()[i];
      *v++ = x.q[i] - sim.q_ref()[i];
    }
    for (int k = 0; k < diagnostics_; ++k) *v++ = sim.controller().diagnostic(k, i);
    if (with_upsilon_) {
      const JointModule& m = model.modules[static_cast<std::size_t>(i)];
      *v++ = -sim.disturbance()[i] / (m.rotor_inertia * m.gear_ratio);
    }
  }
}

}  // namespace mrm
