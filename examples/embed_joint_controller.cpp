// Embedding one module's controller in a joint's real-time loop.
//
// A joint module runs its own controller on its own signals: encoder, velocity estimate, joint
// torque sensor, its reference, and the command it issued last. This example builds the paper's
// controller (nn_itsmc) with the paper's gains for one module, then runs it at 10 kHz against a
// stand-in for the hardware (a single-joint model with a motor-side disturbance). On real
// hardware, replace `read_sensors()` and `write_command()` with the drive's I/O; the update
// itself allocates, throws, locks and prints nothing.
#include <cmath>
#include <cstdio>

#include "mrm/controllers/nn_itsmc.hpp"

namespace {

// Stand-in hardware: link inertia J (kg m^2) behind a reducer, motor-side disturbance.
struct StandInJoint {
  double J = 0.05, I_m = 3.45e-5, gamma = 101.0;
  double q = 0.0, dq = 0.0, tau_s = 0.0;  // tau_s: joint side, N m
  void step(double u_motor, double t, double dt) {
    const double d = 0.05 * std::sin(t);  // motor side, N m
    const double ddq = gamma * (u_motor - d) / (J + I_m * gamma * gamma);
    tau_s = J * ddq;  // what the sensor measures
    dq += dt * ddq;
    q += dt * dq;
  }
};

}  // namespace

int main() {
  mrm::NnItsmcGains gains;        // the paper's gains (lambda = 10, mu = 10, nu = 3, ...)
  gains.rotor_inertia = 3.45e-5;  // this module's motor, kg m^2
  gains.gear_ratio = 101.0;
  if (const mrm::GainProblem p = gains.validate()) {
    std::fprintf(stderr, "bad gain %s: expected %s\n", p.gain.c_str(), p.expected.c_str());
    return 2;
  }
  mrm::NnItsmcOptions options;
  options.switching = mrm::Switching::saturation;  // a boundary layer: no chattering on the drive
  mrm::NnItsmcJointController controller(gains, options);

  StandInJoint joint;
  const double dt = 1e-4;  // 10 kHz
  double u = 0.0, worst = 0.0;
  for (long k = 0; k <= 50000; ++k) {
    const double t = k * dt;
    mrm::JointSignals in;  // read_sensors()
    in.t = t;
    in.q = joint.q;
    in.dq = joint.dq;
    in.tau_s = joint.tau_s;
    in.q_ref = 0.5 * std::sin(t);
    in.dq_ref = 0.5 * std::cos(t);
    in.ddq_ref = -0.5 * std::sin(t);
    in.u_prev = u;
    if (k == 0) controller.reset(in);
    if (controller.update(in, dt, u) != mrm::ControlStatus::ok) {
      std::fprintf(stderr, "controller status not ok at t = %g s\n", t);
      return 1;
    }
    joint.step(u, t, dt);  // write_command(u): motor-side torque, N m
    if (t > 1.0) worst = std::max(worst, std::abs(joint.q - in.q_ref));
  }
  std::printf("5 s at 10 kHz: max |e| after 1 s = %.3e rad, s = %.3e\n", worst, controller.diagnostic(0));
  return 0;
}
