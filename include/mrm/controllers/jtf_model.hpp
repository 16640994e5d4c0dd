#pragma once
// The nominal joint model every decentralized controller designs against (paper Eq. 3):
//   q_dd = B tau + (unknown: coupling H, friction/fault F, disturbance Upsilon) - B tau_s/gamma,
//   B = 1/(I_m gamma),
// with tau the MOTOR-side torque and tau_s the JOINT-side torque-sensor reading. Joint torque
// feedback (JTF) cancels the measured load: the command that asks for the joint acceleration
// a (rad/s^2) is u = tau_s/gamma + B^-1 a.
namespace mrm {

// B = 1/(I_m gamma), (rad/s^2) per N m of motor torque.
inline double jtf_input_gain(double rotor_inertia, double gear_ratio) noexcept {
  return 1.0 / (rotor_inertia * gear_ratio);
}

// u = tau_s/gamma + B^-1 a: motor-side command (N m) for the nominal joint acceleration a.
inline double jtf_command(double B, double tau_s, double gear_ratio, double acceleration) noexcept {
  return tau_s / gear_ratio + acceleration / B;
}

}  // namespace mrm
