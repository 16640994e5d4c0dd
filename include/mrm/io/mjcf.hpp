#pragma once
// Export of a Model as MuJoCo MJCF (XML), for the independent-reference comparison against
// MuJoCo (docs/mujoco_reference.md). The export is exact for the physics MuJoCo can represent:
// a rigid-body chain of hinge joints with reflected rotor inertia (armature = I_m gamma^2),
// viscous friction (joint damping = gamma * viscous) and motor-side commands (motor actuators
// with gear = gamma, so ctrl is the motor-side torque in N m). Coulomb/Stribeck friction and the
// rotor coupling terms (rotor_coupling: true) have no MuJoCo counterpart: they are left out, and
// an XML comment in the output says so.
#include <string>

#include "mrm/multibody/model.hpp"

namespace mrm {

// MJCF text for `model`: nested bodies, one hinge joint and one motor actuator per module, the
// link inertia as principal axes (quat + diaginertia, computed here to round-off; MuJoCo's own
// diagonalization of fullinertia is only ~1e-7 accurate),
// <option timestep gravity integrator>, contacts/limits/frictionloss disabled. `integrator` is a
// MuJoCo integrator name ("RK4" or "Euler"; also "implicit"). Doubles are printed with %.17g.
// Throws std::invalid_argument on an unknown integrator or a non-positive timestep.
std::string export_mjcf(const Model& model, double timestep, const std::string& integrator);

}  // namespace mrm
