#pragma once
// The two parts of the plant's dynamics stage (dynamics_stage.cpp), for the integrator.
#include "internal.hpp"

namespace mrm::detail {

// The part that depends on (q, dq) only: kinematics, friction, and the factorization (the
// articulated inertias of either ABA variant); reused when (q, dq) is bitwise that of the last call.
// remember = false: (q, dq) is known to be new; neither check nor record it for reuse.
PlantStatus dynamics_state(const PlantModel& pm, PlantData& pd, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                           bool remember = true) noexcept;

// The solve: link side M q'' + b = tau_s and motor side Eq. (1) together, with the actuation
// (tau, d, phi) now in pd. Needs dynamics_state() at the same (q, dq).
PlantStatus dynamics_solve(const PlantModel& pm, PlantData& pd) noexcept;

}  // namespace mrm::detail
