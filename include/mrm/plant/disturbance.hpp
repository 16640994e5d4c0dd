#pragma once
// The disturbance torque the plant adds, as a scenario file gives it.
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"

namespace mrm {

enum class DisturbanceSide { motor, joint };

// Per-joint disturbance torque d_i(t, theta, dtheta). side == motor: N m on the motor side, as
// paper Eq. (2) writes tau_id; side == joint: N m at the joint, divided by gamma on the motor side.
struct DisturbanceSpec {
  bool given = false;
  DisturbanceSide side = DisturbanceSide::motor;
  std::vector<std::string> torque;
  SourceLocation where;
};

}  // namespace mrm
