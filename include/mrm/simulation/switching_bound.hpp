#pragma once
// What the switching term of a joint-torque-feedback sliding-mode law (pid_smc, nftsmc) must
// reject, per joint, in the laws' own unit: rad/s^2 at the joint (docs/controllers.md,
// "The switching gain's bound").
//
// Both laws command u = tau_s/gamma + B^-1 a (B = 1/(I_m gamma), nominal) and reach their
// surface when the switching gain k exceeds |delta|, the joint acceleration that the nominal
// model (paper Eq. 3 with H = F = Upsilon = 0) leaves out. From the plant's motor equation
// (Eq. 1 with Eq. 2; docs/model.md), with the command unsaturated:
//   delta_i = q_dd_i - a_i = -B d_i - B f_i(dq_i) - c_i/gamma_i + phi_i + B (tau_s_hat - tau_s)/gamma_i
// d: the motor-side disturbance, f: the motor-side friction, c_i = z_i^T omega_dot_{i-1} the
// rotor coupling of Eq. 1, phi: an acceleration fault (not part of the design condition), and
// the last term the torque sensor's one-period lag (it scales with the command's own change and
// decays within a few periods: it widens the chattering band but is no bound to exceed; see the
// docs). The bound is evaluated along the scenario's reference, where a sliding law keeps the arm.
#include <vector>

#include "mrm/simulation/scenario.hpp"

namespace mrm {

struct SwitchingBound {
  // rad/s^2 at the joint, the largest magnitude over the sampled run:
  double disturbance = 0.0;  // B |d| (side: motor) or B |d| / gamma (side: joint)
  double friction = 0.0;     // B (viscous max|dq_d| + coulomb + stribeck): |f| cannot exceed it
  double coupling = 0.0;     // |c_i| / gamma_i along the reference (0 without rotor_coupling)
  // The largest switching gain (rad/s^2) that the rated limits can hold for as long as the
  // switching term keeps one sign, along the reference: min over t of
  // min(u_max - u_0, u_0 - u_min) gamma / (M_ii + I_m gamma^2), with u_0 = tau_s,d/gamma +
  // I_m gamma ddq_d the command that tracks (tau_s,d = M ddq_d + C dq_d + G): the torque sensor
  // feeds the link's share M_ii k back into the command, so a held k asks for (M_ii + I_m gamma^2)
  // k / gamma. A gain above it saturates while the sign is held (measured: docs/controllers.md).
  double authority = 0.0;
  double total() const noexcept { return disturbance + friction + coupling; }
};

// One bound per joint for the scenario's robot, reference and disturbance, sampled every
// `step` seconds over [0, duration] (the expressions are smooth in the shipped scenarios;
// disturbance expressions that read tau are evaluated at tau = each rated limit and 0). Faults
// are left out: the bound is the fault-free design condition. Throws std::invalid_argument for
// a scenario without a reference.
std::vector<SwitchingBound> switching_bounds(const Scenario& scenario, double step = 1e-3);

}  // namespace mrm
