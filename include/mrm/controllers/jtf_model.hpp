#pragma once
// The nominal joint model every decentralized controller designs against (paper Eq. 3):
//   q_dd = B tau + (unknown: coupling H, friction/fault F, disturbance Upsilon) - B tau_s/gamma,
//   B = 1/(I_m gamma),
// with tau the MOTOR-side torque and tau_s the JOINT-side torque-sensor reading. Joint torque
// feedback (JTF) cancels the measured load: the command that asks for the joint acceleration
// a (rad/s^2) is u = tau_s/gamma + B^-1 a.
#include "mrm/controllers/scalar.hpp"

namespace mrm {

// B = 1/(I_m gamma), (rad/s^2) per N m of motor torque.
template <LawScalar Scalar>
inline Scalar jtf_input_gain(Scalar rotor_inertia, Same<Scalar> gear_ratio) noexcept {
  return Scalar(1) / (rotor_inertia * gear_ratio);
}

// u = tau_s/gamma + B^-1 a: motor-side command (N m) for the nominal joint acceleration a.
template <LawScalar Scalar>
inline Scalar jtf_command(Scalar B, Same<Scalar> tau_s, Same<Scalar> gear_ratio, Same<Scalar> acceleration) noexcept {
  return tau_s / gear_ratio + acceleration / B;
}

}  // namespace mrm
