#pragma once
// plant_actuate in two halves around the evaluation of the fault and disturbance expressions, so
// that a lockstep batch (batched_plant.cpp) evaluates them for all its lanes at once
// (expression_lanes.hpp) between the halves; plant_actuate (actuation.cpp) evaluates them one at
// a time. Either way the values are the expressions' own (pure functions of their variables).
#include "mrm/plant/plant.hpp"

namespace mrm::detail {

// The reuse check, the expressions' variables (t, theta, dtheta; tau after saturation) and the
// saturation. Returns false when the outputs are complete (reused, or saturation only); true when
// the caller must write in.fault_value[e] for every e with in.fault_expr_wanted[e] and every
// in.disturbance_value[i] (each the expression's eval()) and then call plant_actuate_end.
bool plant_actuate_begin(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& dq, const Eigen::VectorXd& u, bool control_instant) noexcept;

// The faults and the disturbance from those values, and the reuse keys (same arguments).
void plant_actuate_end(const PlantModel& pm, PlantData& pd, double t, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& dq, const Eigen::VectorXd& u, bool control_instant) noexcept;

}  // namespace mrm::detail
