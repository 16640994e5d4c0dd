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

// Optional collision geometry (the URDF meshes are not shipped, and MuJoCo 2.2.2 reads no DAE):
// a massless capsule along each link, from its joint to the next joint (the last link: to twice
// its COM; a sphere where that is shorter than the radius), with contype 1 and conaffinity 0 (it touches geoms with
// conaffinity 1, e.g. a table, never the arm itself); contacts and equality constraints are then enabled.
struct MjcfCollision {
  bool capsules = false;
  double radius = 0.04;  // m
};
std::string export_mjcf(const Model& model, double timestep, const std::string& integrator,
                        const MjcfCollision& collision);

}  // namespace mrm
