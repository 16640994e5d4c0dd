#pragma once
// The trajectory's columns, defined once for every sink (the CSV file, the Python module's
// arrays): t, then for each joint j = 1..n: q{j} (rad), dq{j} (rad/s), u{j} (commanded, motor
// side N m), tau{j} (applied, motor side N m), tau_s{j} (torque sensor, joint side N m), d{j}
// (disturbance, motor side N m), and with a reference q_ref{j}, dq_ref{j}, e{j} = q - q_ref;
// then the controller's per-joint diagnostics (e.g. s{j}, omega_hat{j}) and, when it has an
// observer (omega_hat), upsilon{j} = -d/(I_m gamma), the disturbance part of the observer's
// target in rad/s^2 (paper Eq. 3).
#include <cstddef>
#include <string>
#include <vector>

#include "mrm/simulation/simulator.hpp"

namespace mrm {

class TrajectoryColumns {
 public:
  TrajectoryColumns() = default;
  explicit TrajectoryColumns(const Simulator& sim);  // allocates (the names)
  const std::vector<std::string>& names() const noexcept { return names_; }
  std::size_t size() const noexcept { return names_.size(); }
  // Writes the size() values of the current instant to row[0..size()). Allocates nothing.
  void fill(const Simulator& sim, double* row) const noexcept;

 private:
  std::vector<std::string> names_;
  int diagnostics_ = 0;
  bool with_upsilon_ = false;
};

}  // namespace mrm
